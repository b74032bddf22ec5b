# error: (top level): not YAML: end of sequence flow not found
q_diag: [1e-9, 1e-9
