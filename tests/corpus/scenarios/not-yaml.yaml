# error: (yaml): end of sequence flow not found at line 4
name: corpus
followers: [ {id: follower1, start: [-3b, 2.4b
