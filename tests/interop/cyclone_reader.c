// shoal-test-cyclone: an Eclipse Cyclone DDS 0.10 program (C API), not Shoal
// and not Fast DDS, that reads a Shoal run from its types as idlc compiles
// idl/shoal.idl. It proves that another DDS implementation can read what
// Shoal publishes, in the partitions Shoal says, and that a run survives a
// foreign writer's malformed sample.
//
//   shoal-test-cyclone read DOMAIN RUN TROOP OUT [GROUP_PARTITION...]
//     reads RobotState in shoal/RUN/troop/TROOP, and GroupInfo in each
//     shoal/RUN/GROUP_PARTITION (e.g. global, troop/1), until SIGTERM or
//     SIGINT; writes one JSON line per sample to OUT (a file: a pipe would
//     fill and stall the reader), then exits 0.
//   shoal-test-cyclone malformed DOMAIN RUN TROOP ROBOT READERS
//     waits until READERS readers of RobotState in shoal/RUN/troop/TROOP are
//     matched, writes two RobotState samples no run may accept (robot ROBOT
//     at a NaN pose; an unknown robot id), waits for them to be acknowledged,
//     prints {"written":2,"acknowledged":true|false} and exits 0 (1 when the
//     readers never matched).
#include <dds/dds.h>
#include <math.h>
#include <signal.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "shoal.h"

#define MAX_GROUP_READERS 8
#define PARTITION_CHARS 256
// A robot id no scenario uses (scenario ids are small; validation caps them far below).
#define UNKNOWN_ROBOT 4000000000u

static volatile sig_atomic_t g_stop = 0;
static void on_signal(int sig) {
  (void)sig;
  g_stop = 1;
}

static int usage(const char* self) {
  fprintf(stderr,
          "usage: %s read DOMAIN RUN TROOP OUT [GROUP_PARTITION...]\n"
          "       %s malformed DOMAIN RUN TROOP ROBOT READERS\n",
          self, self);
  return 2;
}

// Parses a whole decimal number into *out; 0 when `s` is not one.
static int parse_number(const char* s, unsigned long max, unsigned long* out) {
  char* end = NULL;
  const unsigned long v = strtoul(s, &end, 10);
  if (*s == '\0' || *end != '\0' || v > max) return 0;
  *out = v;
  return 1;
}

static dds_entity_t in_partition(dds_entity_t participant, int publish, const char* partition) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_partition1(q, partition);
  const dds_entity_t e = publish ? dds_create_publisher(participant, q, NULL)
                                 : dds_create_subscriber(participant, q, NULL);
  dds_delete_qos(q);
  return e;
}

// Reliable and keeping every sample: a sample Shoal's writer sent must not
// be overwritten before this program has printed it.
static dds_qos_t* reliable_qos(void) {
  dds_qos_t* q = dds_create_qos();
  dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(10));
  dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
  return q;
}

static void print_state(FILE* out, const char* partition, const shoal_msg_RobotState* s) {
  fprintf(out,
          "{\"topic\":\"robot_state\",\"partition\":\"%s\",\"robot_id\":%u,\"troop_id\":%u,"
          "\"tick\":%llu,\"x\":%.17g,\"y\":%.17g,\"theta\":%.17g,\"arrived\":%s,\"lost\":%s}\n",
          partition, s->robot_id, s->troop_id, (unsigned long long)s->tick, s->pose.x, s->pose.y,
          s->pose.theta, s->arrived ? "true" : "false", s->lost ? "true" : "false");
}

static void print_group(FILE* out, const char* partition, const shoal_msg_GroupInfo* g) {
  fprintf(out,
          "{\"topic\":\"group_info\",\"partition\":\"%s\",\"troop_id\":%u,\"tick\":%llu,"
          "\"leader_id\":%u,\"size\":%u,\"hull\":%u,\"remaining_distance\":%.17g}\n",
          partition, g->troop_id, (unsigned long long)g->tick, g->leader_id, g->size,
          g->hull._length, g->remaining_distance);
}

// Takes every sample waiting on `reader` and prints it; returns how many.
static int drain(dds_entity_t reader, FILE* out, const char* partition, int is_state) {
  enum { BATCH = 64 };
  void* samples[BATCH] = {NULL};
  dds_sample_info_t infos[BATCH];
  int printed = 0;
  for (;;) {
    const dds_return_t n = dds_take(reader, samples, infos, BATCH, BATCH);
    if (n <= 0) break;
    for (dds_return_t i = 0; i < n; ++i) {
      if (!infos[i].valid_data) continue;
      if (is_state)
        print_state(out, partition, samples[i]);
      else
        print_group(out, partition, samples[i]);
      ++printed;
    }
    dds_return_loan(reader, samples, n);
  }
  return printed;
}

static int read_run(dds_entity_t participant, const char* run, unsigned long troop, FILE* out,
                    int groups, char** group_partitions) {
  const dds_entity_t state_topic =
      dds_create_topic(participant, &shoal_msg_RobotState_desc, "shoal/robot_state", NULL, NULL);
  const dds_entity_t group_topic =
      dds_create_topic(participant, &shoal_msg_GroupInfo_desc, "shoal/group_info", NULL, NULL);
  if (state_topic < 0 || group_topic < 0) {
    fprintf(stderr, "shoal-test-cyclone: cannot create topics: %s\n",
            dds_strretcode(state_topic < 0 ? state_topic : group_topic));
    fclose(out);
    return 1;
  }
  dds_qos_t* q = reliable_qos();
  char state_partition[PARTITION_CHARS];
  snprintf(state_partition, sizeof state_partition, "shoal/%s/troop/%lu", run, troop);
  const dds_entity_t state_reader =
      dds_create_reader(in_partition(participant, 0, state_partition), state_topic, q, NULL);
  char group_partition[MAX_GROUP_READERS][PARTITION_CHARS];
  dds_entity_t group_reader[MAX_GROUP_READERS];
  for (int i = 0; i < groups; ++i) {
    snprintf(group_partition[i], PARTITION_CHARS, "shoal/%s/%s", run, group_partitions[i]);
    group_reader[i] =
        dds_create_reader(in_partition(participant, 0, group_partition[i]), group_topic, q, NULL);
  }
  dds_delete_qos(q);
  while (!g_stop) {
    drain(state_reader, out, state_partition, 1);
    for (int i = 0; i < groups; ++i) drain(group_reader[i], out, group_partition[i], 0);
    dds_sleepfor(DDS_MSECS(10));
  }
  drain(state_reader, out, state_partition, 1);
  for (int i = 0; i < groups; ++i) drain(group_reader[i], out, group_partition[i], 0);
  fclose(out);
  return 0;
}

static int publish_malformed(dds_entity_t participant, const char* run, unsigned long troop,
                             unsigned long robot, unsigned long readers) {
  const dds_entity_t topic =
      dds_create_topic(participant, &shoal_msg_RobotState_desc, "shoal/robot_state", NULL, NULL);
  char partition[PARTITION_CHARS];
  snprintf(partition, sizeof partition, "shoal/%s/troop/%lu", run, troop);
  dds_qos_t* q = reliable_qos();
  // Shoal's state readers are transient-local, and match no volatile writer.
  dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
  const dds_entity_t writer =
      dds_create_writer(in_partition(participant, 1, partition), topic, q, NULL);
  dds_delete_qos(q);
  if (topic < 0 || writer < 0) {
    fprintf(stderr, "shoal-test-cyclone: cannot create the writer\n");
    return 1;
  }
  // The run's agents make their readers once they have the Scenario: wait for
  // them (and stop waiting after a minute, or when told to).
  dds_publication_matched_status_t st = {0};
  for (int waited = 0; !g_stop && waited < 6000; ++waited) {
    dds_get_publication_matched_status(writer, &st);
    if (st.current_count >= readers) break;
    dds_sleepfor(DDS_MSECS(10));
  }
  if (st.current_count < readers) {
    fprintf(stderr, "shoal-test-cyclone: %u of %lu readers in %s matched\n", st.current_count,
            readers, partition);
    return 1;
  }
  shoal_msg_RobotState s;
  memset(&s, 0, sizeof s);
  s.robot_id = (uint32_t)robot;
  s.troop_id = (uint32_t)troop;
  s.tick = 10;
  s.pose.x = NAN;  // a robot of the troop, at a position no body can have
  const dds_return_t nan_rc = dds_write(writer, &s);
  s.robot_id = UNKNOWN_ROBOT;  // a robot of no scenario, at a position a body could have
  s.pose.x = 0.5;
  const dds_return_t unknown_rc = dds_write(writer, &s);
  const int acked = dds_wait_for_acks(writer, DDS_SECS(30)) == DDS_RETCODE_OK;
  printf("{\"written\":%d,\"acknowledged\":%s}\n", (nan_rc == 0) + (unknown_rc == 0),
         acked ? "true" : "false");
  fflush(stdout);
  return 0;
}

int main(int argc, char** argv) {
  if (argc < 5) return usage(argv[0]);
  const char* role = argv[1];
  unsigned long domain = 0, troop = 0;
  if (!parse_number(argv[2], 232, &domain) || !parse_number(argv[4], 0xffffffffu, &troop)) {
    fprintf(stderr, "shoal-test-cyclone: DOMAIN (0-232) and TROOP must be numbers, got %s %s\n",
            argv[2], argv[4]);
    return 2;
  }
  signal(SIGTERM, on_signal);
  signal(SIGINT, on_signal);
  int rc;
  if (strcmp(role, "read") == 0 && argc - 6 <= MAX_GROUP_READERS && argc >= 6) {
    FILE* out = fopen(argv[5], "w");
    if (!out) {
      fprintf(stderr, "shoal-test-cyclone: cannot write %s\n", argv[5]);
      return 1;
    }
    const dds_entity_t participant = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
    if (participant < 0) {
      fprintf(stderr, "shoal-test-cyclone: no participant: %s\n", dds_strretcode(participant));
      fclose(out);
      return 1;
    }
    rc = read_run(participant, argv[3], troop, out, argc - 6, argv + 6);
    dds_delete(participant);
  } else if (strcmp(role, "malformed") == 0 && argc == 7) {
    unsigned long robot = 0, readers = 0;
    if (!parse_number(argv[5], 0xffffffffu, &robot) || !parse_number(argv[6], 100000, &readers)) {
      fprintf(stderr, "shoal-test-cyclone: ROBOT and READERS must be numbers, got %s %s\n", argv[5],
              argv[6]);
      return 2;
    }
    const dds_entity_t participant = dds_create_participant((dds_domainid_t)domain, NULL, NULL);
    if (participant < 0) {
      fprintf(stderr, "shoal-test-cyclone: no participant: %s\n", dds_strretcode(participant));
      return 1;
    }
    rc = publish_malformed(participant, argv[3], troop, robot, readers);
    dds_delete(participant);
  } else {
    return usage(argv[0]);
  }
  return rc;
}
