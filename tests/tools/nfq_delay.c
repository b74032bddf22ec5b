/* upwash-test-delay: link delay for the test hosts, in user space.
 *
 * This machine's kernel has no netem (CONFIG_NET_SCH_NETEM is off), so tests/integration/hosts.sh
 * cannot ask tc for a delayed link. It has NFQUEUE instead: a netfilter rule hands each matching
 * packet to a user-space program, which holds it (the packet stays in the kernel; the program gets
 * only its id and metadata) and later says NF_ACCEPT or NF_DROP for it by id. This program is that
 * listener: it binds queue N and accepts each packet D +- J ms after it read it, the delay drawn
 * uniformly from [D - J, D + J] per packet.
 *
 *   upwash-test-delay --queue N --delay-ms D [--jitter-ms J] [--seed S] [--max-held M]
 *
 * hosts_delay (tests/integration/hosts.sh) starts one inside each test host's network namespace
 * and then adds the rule that queues the host's UDP input from eth0 to it. Once bound it prints
 * "upwash-test-delay: queue N ready" on stderr; hosts.sh waits for that line before adding the
 * rule (the rule has no `bypass`: while nobody listens, the kernel drops what it queues).
 *
 * Order: the held packets are kept in a min-heap by due time (ties by arrival), so with J = 0 they
 * leave in arrival order; with jitter a packet can overtake an earlier one (a reordering link, as
 * netem's jitter without a rate). Verdicts by id out of order are fine for nfnetlink_queue.
 * The kernel holds at most M packets for the queue (--max-held, 8192 by default,
 * nfq_set_queue_maxlen); beyond that it drops them and counts them in
 * /proc/net/netfilter/nfnetlink_queue (queue_dropped), which this program prints on exit.
 * The delay is measured from when this program reads the packet, so it adds its own wake-up and
 * scheduling latency (tens of microseconds on an idle machine, more on a busy one).
 *
 * SIGTERM or SIGINT: accept every packet still held (and any already queued behind them), print
 * the counts on stderr, exit 0.
 */
#define _GNU_SOURCE
#include <errno.h>
#include <inttypes.h>
#include <limits.h>
#include <poll.h>
#include <signal.h>
#include <stdint.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/socket.h>
#include <time.h>
#include <unistd.h>

#include <arpa/inet.h>
#include <linux/netfilter.h>
#include <libnetfilter_queue/libnetfilter_queue.h>

static const char usage_text[] =
    "usage: upwash-test-delay --queue N --delay-ms D [--jitter-ms J] [--seed S] [--max-held M]\n"
    "Binds NFQUEUE queue N and accepts each packet D +- J ms after it arrives (uniform in\n"
    "[D - J, D + J]; J <= D; jitter can reorder packets). --seed S makes the delays repeatable\n"
    "(default: from the time and pid). --max-held M: the kernel queue's length (default 8192;\n"
    "beyond it the kernel drops). Prints \"upwash-test-delay: queue N ready\" on stderr once bound.\n"
    "SIGTERM/SIGINT: accepts everything still held, prints the counts, exits 0.\n"
    "Needs CAP_NET_ADMIN in its network namespace (tests/integration/hosts.sh, hosts_delay).\n";

struct held {
  int64_t due_ns;
  uint64_t seq; /* arrival order: breaks ties between equal due times */
  int64_t arrived_ns;
  uint32_t id;
};

struct state {
  struct nfq_handle *h;
  struct nfq_q_handle *qh;
  struct held *heap;
  size_t size, cap;
  uint64_t seq;
  uint64_t rng;
  int64_t delay_ns, jitter_ns;
  int closing; /* accept at once what still comes in */
  /* counts */
  uint64_t delayed, passed_at_stop, verdict_errors, enobufs;
  size_t max_held;
  int64_t hold_min_ns, hold_max_ns;
  double hold_sum_ns;
};

static volatile sig_atomic_t stop_requested = 0;

static void on_signal(int sig) {
  (void)sig;
  stop_requested = 1;
}

static int64_t now_ns(void) {
  struct timespec ts;
  clock_gettime(CLOCK_MONOTONIC, &ts);
  return (int64_t)ts.tv_sec * 1000000000 + ts.tv_nsec;
}

/* splitmix64: small, and the same delays for the same seed on every machine */
static uint64_t next_random(uint64_t *s) {
  uint64_t z = (*s += 0x9E3779B97F4A7C15ULL);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ULL;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBULL;
  return z ^ (z >> 31);
}

static int before(const struct held *a, const struct held *b) {
  return a->due_ns < b->due_ns || (a->due_ns == b->due_ns && a->seq < b->seq);
}

static int heap_push(struct state *st, struct held item) {
  if (st->size == st->cap) {
    size_t cap = st->cap ? st->cap * 2 : 1024;
    struct held *grown = realloc(st->heap, cap * sizeof *grown);
    if (!grown) return -1;
    st->heap = grown;
    st->cap = cap;
  }
  size_t i = st->size++;
  while (i > 0) {
    size_t parent = (i - 1) / 2;
    if (!before(&item, &st->heap[parent])) break;
    st->heap[i] = st->heap[parent];
    i = parent;
  }
  st->heap[i] = item;
  if (st->size > st->max_held) st->max_held = st->size;
  return 0;
}

static struct held heap_pop(struct state *st) {
  struct held top = st->heap[0];
  struct held last = st->heap[--st->size];
  size_t i = 0;
  for (;;) {
    size_t child = 2 * i + 1;
    if (child >= st->size) break;
    if (child + 1 < st->size && before(&st->heap[child + 1], &st->heap[child])) child++;
    if (!before(&st->heap[child], &last)) break;
    st->heap[i] = st->heap[child];
    i = child;
  }
  if (st->size > 0) st->heap[i] = last;
  return top;
}

static void accept_packet(struct state *st, uint32_t id, int64_t arrived_ns, int64_t now) {
  if (nfq_set_verdict(st->qh, id, NF_ACCEPT, 0, NULL) < 0) {
    st->verdict_errors++;
    return;
  }
  int64_t held = now - arrived_ns;
  if (st->delayed == 0 || held < st->hold_min_ns) st->hold_min_ns = held;
  if (st->delayed == 0 || held > st->hold_max_ns) st->hold_max_ns = held;
  st->hold_sum_ns += (double)held;
  st->delayed++;
}

static int on_packet(struct nfq_q_handle *qh, struct nfgenmsg *msg, struct nfq_data *nfa, void *data) {
  (void)qh;
  (void)msg;
  struct state *st = data;
  struct nfqnl_msg_packet_hdr *ph = nfq_get_msg_packet_hdr(nfa);
  if (!ph) return 0;
  uint32_t id = ntohl(ph->packet_id);
  int64_t now = now_ns();
  if (st->closing) { /* stopping: no delay any more */
    if (nfq_set_verdict(st->qh, id, NF_ACCEPT, 0, NULL) < 0)
      st->verdict_errors++;
    else
      st->passed_at_stop++;
    return 0;
  }
  int64_t delay = st->delay_ns;
  if (st->jitter_ns > 0) {
    /* uniform in [-J, J]: 53 random bits as a double in [0, 1) */
    double u = (double)(next_random(&st->rng) >> 11) * (1.0 / 9007199254740992.0);
    delay += (int64_t)((2.0 * u - 1.0) * (double)st->jitter_ns);
  }
  struct held item = {now + delay, st->seq++, now, id};
  if (heap_push(st, item) < 0) accept_packet(st, id, now, now); /* out of memory: let it pass */
  return 0;
}

/* Reads every message waiting on the socket; returns -1 on a fatal error. */
static int drain_socket(struct state *st, int fd, char *buf, size_t len) {
  for (;;) {
    ssize_t n = recv(fd, buf, len, MSG_DONTWAIT);
    if (n >= 0) {
      nfq_handle_packet(st->h, buf, (int)n);
      continue;
    }
    if (errno == EAGAIN || errno == EWOULDBLOCK) return 0;
    if (errno == EINTR) continue;
    if (errno == ENOBUFS) { /* the socket buffer overflowed: the kernel dropped those packets */
      st->enobufs++;
      continue;
    }
    perror("upwash-test-delay: recv");
    return -1;
  }
}

static void release_due(struct state *st, int64_t now) {
  while (st->size > 0 && st->heap[0].due_ns <= now) {
    struct held item = heap_pop(st);
    accept_packet(st, item.id, item.arrived_ns, now);
  }
}

/* The kernel's own counts for queue N (this network namespace's /proc). */
static void print_kernel_counts(unsigned queue) {
  FILE *f = fopen("/proc/net/netfilter/nfnetlink_queue", "r");
  if (!f) return;
  unsigned num, portid, total, mode, range, qdropped, udropped, idseq;
  while (fscanf(f, "%u %u %u %u %u %u %u %u %*[^\n]", &num, &portid, &total, &mode, &range, &qdropped,
                &udropped, &idseq) == 8) {
    if (num == queue)
      fprintf(stderr, "upwash-test-delay: queue %u: kernel queue_dropped %u, user_dropped %u\n", queue,
              qdropped, udropped);
  }
  fclose(f);
}

static int parse_number(const char *flag, const char *text, double lo, double hi, double *out) {
  char *end = NULL;
  errno = 0;
  double v = text ? strtod(text, &end) : 0.0;
  if (!text || end == text || *end != '\0' || errno != 0 || !(v >= lo && v <= hi)) {
    fprintf(stderr, "upwash-test-delay: %s needs a number in [%g, %g], got '%s' (see --help)\n", flag, lo, hi,
            text ? text : "");
    return -1;
  }
  *out = v;
  return 0;
}

int main(int argc, char **argv) {
  double queue = -1, delay_ms = -1, jitter_ms = 0, seed = -1, max_held = 8192;
  for (int i = 1; i < argc; i++) {
    const char *a = argv[i];
    const char *v = i + 1 < argc ? argv[i + 1] : NULL;
    double *target = NULL;
    double lo = 0, hi = 0;
    if (strcmp(a, "--help") == 0 || strcmp(a, "-h") == 0) {
      fputs(usage_text, stdout);
      return 0;
    } else if (strcmp(a, "--queue") == 0) {
      target = &queue, hi = 65535;
    } else if (strcmp(a, "--delay-ms") == 0) {
      target = &delay_ms, hi = 60000;
    } else if (strcmp(a, "--jitter-ms") == 0) {
      target = &jitter_ms, hi = 60000;
    } else if (strcmp(a, "--seed") == 0) {
      target = &seed, hi = 9007199254740992.0;
    } else if (strcmp(a, "--max-held") == 0) {
      target = &max_held, lo = 1, hi = 1 << 20;
    } else {
      fprintf(stderr, "upwash-test-delay: unknown argument '%s' (see --help)\n", a);
      return 2;
    }
    if (parse_number(a, v, lo, hi, target) < 0) return 2;
    i++;
  }
  if (queue < 0 || delay_ms < 0) {
    fprintf(stderr, "upwash-test-delay: --queue and --delay-ms are required (see --help)\n");
    return 2;
  }
  if (queue != (double)(unsigned)queue || max_held != (double)(unsigned)max_held) {
    fprintf(stderr, "upwash-test-delay: --queue and --max-held take whole numbers\n");
    return 2;
  }
  if (jitter_ms > delay_ms) {
    fprintf(stderr, "upwash-test-delay: --jitter-ms %g exceeds --delay-ms %g (the delay would be negative)\n",
            jitter_ms, delay_ms);
    return 2;
  }
  unsigned qnum = (unsigned)queue;

  struct state st;
  memset(&st, 0, sizeof st);
  st.delay_ns = (int64_t)(delay_ms * 1e6);
  st.jitter_ns = (int64_t)(jitter_ms * 1e6);
  st.rng = seed >= 0 ? (uint64_t)seed : ((uint64_t)now_ns() ^ ((uint64_t)getpid() << 32));

  /* Block the signals except inside ppoll, so a stop request is never lost between checks. */
  sigset_t block, wait_mask;
  sigemptyset(&block);
  sigaddset(&block, SIGTERM);
  sigaddset(&block, SIGINT);
  sigprocmask(SIG_BLOCK, &block, &wait_mask);
  sigdelset(&wait_mask, SIGTERM);
  sigdelset(&wait_mask, SIGINT);
  struct sigaction sa;
  memset(&sa, 0, sizeof sa);
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGTERM, &sa, NULL);
  sigaction(SIGINT, &sa, NULL);

  /* Since Linux 3.8 nfq_bind_pf is neither needed nor meaningful: not called. */
  st.h = nfq_open();
  if (!st.h) {
    perror("upwash-test-delay: nfq_open");
    return 1;
  }
  st.qh = nfq_create_queue(st.h, (uint16_t)qnum, on_packet, &st);
  if (!st.qh) {
    fprintf(stderr, "upwash-test-delay: cannot bind queue %u: %s (bound by another program? CAP_NET_ADMIN?)\n",
            qnum, strerror(errno));
    nfq_close(st.h);
    return 1;
  }
  if (nfq_set_mode(st.qh, NFQNL_COPY_META, 0) < 0) {
    perror("upwash-test-delay: nfq_set_mode");
    return 1;
  }
  if (nfq_set_queue_maxlen(st.qh, (uint32_t)max_held) < 0) {
    perror("upwash-test-delay: nfq_set_queue_maxlen");
    return 1;
  }
  int fd = nfq_fd(st.h);
  /* Room for bursts between two reads (a metadata-only message is a few hundred bytes of skb). */
  int rcvbuf = 8 << 20;
  if (setsockopt(fd, SOL_SOCKET, SO_RCVBUFFORCE, &rcvbuf, sizeof rcvbuf) < 0)
    setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &rcvbuf, sizeof rcvbuf);
  static char buf[65536];
  fprintf(stderr, "upwash-test-delay: queue %u ready (delay %g ms, jitter %g ms, max held %u)\n", qnum,
          delay_ms, jitter_ms, (unsigned)max_held);
  fflush(stderr);

  int status = 0;
  while (!stop_requested) {
    struct timespec timeout, *tp = NULL;
    if (st.size > 0) {
      int64_t wait = st.heap[0].due_ns - now_ns();
      if (wait < 0) wait = 0;
      timeout.tv_sec = (time_t)(wait / 1000000000);
      timeout.tv_nsec = (long)(wait % 1000000000);
      tp = &timeout;
    }
    struct pollfd pfd = {fd, POLLIN, 0};
    int r = ppoll(&pfd, 1, tp, &wait_mask);
    if (r < 0 && errno != EINTR) {
      perror("upwash-test-delay: ppoll");
      status = 1;
      break;
    }
    if (r > 0 && (pfd.revents & POLLIN) && drain_socket(&st, fd, buf, sizeof buf) < 0) {
      status = 1;
      break;
    }
    release_due(&st, now_ns());
  }

  /* Stop: everything held goes now, then whatever the kernel queued meanwhile. */
  st.closing = 1;
  int64_t now = now_ns();
  while (st.size > 0) {
    struct held item = heap_pop(&st);
    accept_packet(&st, item.id, item.arrived_ns, now);
  }
  drain_socket(&st, fd, buf, sizeof buf);
  fprintf(stderr,
          "upwash-test-delay: queue %u: delayed %" PRIu64 " packets, max held %zu, held min/mean/max "
          "%.3f/%.3f/%.3f ms, passed undelayed at the stop %" PRIu64 ", verdict errors %" PRIu64
          ", socket overflows %" PRIu64 "\n",
          qnum, st.delayed, st.max_held, (double)st.hold_min_ns / 1e6,
          st.delayed ? st.hold_sum_ns / (double)st.delayed / 1e6 : 0.0, (double)st.hold_max_ns / 1e6,
          st.passed_at_stop, st.verdict_errors, st.enobufs);
  print_kernel_counts(qnum);
  nfq_destroy_queue(st.qh);
  nfq_close(st.h);
  free(st.heap);
  return status;
}
