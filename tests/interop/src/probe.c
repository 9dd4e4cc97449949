/* veer_cyclone_probe: a ROS 2 client on Cyclone DDS, without ROS, for the interop tests.
 *
 * The types come from veer_interfaces' .idl files compiled by Cyclone's idlc; only the DDS
 * names are ROS 2's: topics rt/<name>, services rq/<name>Request and rr/<name>Reply, types
 * pkg::msg::dds_::Name_ (idlc names them pkg::msg::Name, so each topic descriptor is copied
 * with the ROS type name). Every command prints one JSON object a line on stdout and runs
 * until its condition holds or --timeout passes (exit 0 on success, 2 on timeout, 1 on error).
 *
 *   veer_cyclone_probe echo TOPIC TYPE [--qos default|sensor|latched] [--count N] [--raw]
 *       Subscribes and prints each sample decoded (or, with --raw, its CDR bytes in hex as
 *       received, encapsulation header included). TYPE is pkg/msg/Name.
 *   veer_cyclone_probe pub TOPIC TYPE X Y YAW [--frame F] [--readers N] [--repeat N]
 *       Publishes a geometry_msgs/msg/PoseStamped or PoseWithCovarianceStamped (N times, every
 *       0.5 s) once N readers matched, and waits for them to acknowledge it.
 *   veer_cyclone_probe discovery [--count N]
 *       Reads ros_discovery_info (rmw_dds_common/msg/ParticipantEntitiesInfo).
 *   veer_cyclone_probe endpoints
 *       Prints the participants, writers and readers that Cyclone discovered: keys (GUIDs),
 *       topic and type names, USER_DATA, reliability and durability.
 *   veer_cyclone_probe param-get NODE NAME...  |  param-set NODE NAME DOUBLE  |  param-list NODE
 *       Calls NODE/get_parameters, set_parameters or list_parameters. A plain DDS writer
 *       cannot carry rmw_fastrtps's related sample identity, so the request goes without it and
 *       the first reply is taken (the probe is the only client); see docs/interop.md.
 *
 * Domain: ROS_DOMAIN_ID (default 0). Transport and discovery: CYCLONEDDS_URI, set by the tests.
 */
#include <inttypes.h>
#include <math.h>
#include <stdbool.h>
#include <stddef.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>

#include "dds/dds.h"
#include "dds/ddsi/ddsi_serdata.h"

#include "builtin_interfaces/msg/Time.h"
#include "geometry_msgs/msg/PoseArray.h"
#include "geometry_msgs/msg/PoseStamped.h"
#include "geometry_msgs/msg/PoseWithCovarianceStamped.h"
#include "geometry_msgs/msg/Twist.h"
#include "geometry_msgs/msg/TwistStamped.h"
#include "nav_msgs/msg/OccupancyGrid.h"
#include "nav_msgs/msg/Odometry.h"
#include "nav_msgs/msg/Path.h"
#include "rcl_interfaces/msg/Log.h"
#include "rcl_interfaces/msg/ParameterEvent.h"
#include "rcl_interfaces/srv/GetParameters.h"
#include "rcl_interfaces/srv/ListParameters.h"
#include "rcl_interfaces/srv/SetParameters.h"
#include "rmw_dds_common/msg/ParticipantEntitiesInfo.h"
#include "rosgraph_msgs/msg/Clock.h"
#include "sensor_msgs/msg/LaserScan.h"
#include "std_msgs/msg/String.h"
#include "tf2_msgs/msg/TFMessage.h"
#include "veer_msgs/msg/SimulationStatus.h"
#include "visualization_msgs/msg/MarkerArray.h"

typedef void (*print_fn)(const void *sample);

typedef struct {
  const char *ros_name; /* pkg/msg/Name */
  const dds_topic_descriptor_t *desc;
  print_fn print;
} type_entry;

/* ------------------------------------------------------------------ JSON output */

static void json_str(const char *s) {
  putchar('"');
  for (const unsigned char *p = (const unsigned char *)(s ? s : ""); *p; ++p) {
    if (*p == '"' || *p == '\\') printf("\\%c", *p);
    else if (*p < 0x20) printf("\\u%04x", *p);
    else putchar(*p);
  }
  putchar('"');
}

static void json_num(double v) {
  if (isfinite(v)) printf("%.17g", v);
  else if (isnan(v)) printf("\"nan\"");
  else printf(v > 0 ? "\"inf\"" : "\"-inf\"");
}

static void json_hex(const uint8_t *b, size_t n) {
  putchar('"');
  for (size_t i = 0; i < n; ++i) printf("%02x", b[i]);
  putchar('"');
}

static void print_header(const std_msgs_msg_Header *h) {
  printf("\"stamp\":[%" PRId32 ",%" PRIu32 "],\"frame_id\":", h->stamp.sec, h->stamp.nanosec);
  json_str(h->frame_id);
}

static double yaw_of(const geometry_msgs_msg_Quaternion *q) {
  return atan2(2.0 * (q->w * q->z + q->x * q->y), 1.0 - 2.0 * (q->y * q->y + q->z * q->z));
}

/* ------------------------------------------------------------------ decoders */

static void print_twist(const void *s) {
  const geometry_msgs_msg_Twist *m = s;
  printf("{\"linear\":[");
  json_num(m->linear.x); putchar(','); json_num(m->linear.y); putchar(','); json_num(m->linear.z);
  printf("],\"angular\":[");
  json_num(m->angular.x); putchar(','); json_num(m->angular.y); putchar(','); json_num(m->angular.z);
  printf("]}\n");
}

static void print_twist_stamped(const void *s) {
  const geometry_msgs_msg_TwistStamped *m = s;
  putchar('{'); print_header(&m->header);
  printf(",\"linear_x\":"); json_num(m->twist.linear.x);
  printf(",\"angular_z\":"); json_num(m->twist.angular.z);
  printf("}\n");
}

static void print_scan(const void *s) {
  const sensor_msgs_msg_LaserScan *m = s;
  double lo = INFINITY, hi = -INFINITY;
  uint32_t finite = 0;
  for (uint32_t i = 0; i < m->ranges._length; ++i) {
    const double r = m->ranges._buffer[i];
    if (!isfinite(r)) continue;
    ++finite;
    if (r < lo) lo = r;
    if (r > hi) hi = r;
  }
  putchar('{'); print_header(&m->header);
  printf(",\"angle_min\":"); json_num(m->angle_min);
  printf(",\"angle_max\":"); json_num(m->angle_max);
  printf(",\"angle_increment\":"); json_num(m->angle_increment);
  printf(",\"range_min\":"); json_num(m->range_min);
  printf(",\"range_max\":"); json_num(m->range_max);
  printf(",\"scan_time\":"); json_num(m->scan_time);
  printf(",\"n_ranges\":%" PRIu32 ",\"n_intensities\":%" PRIu32 ",\"n_finite\":%" PRIu32,
         m->ranges._length, m->intensities._length, finite);
  printf(",\"finite_min\":"); json_num(lo);
  printf(",\"finite_max\":"); json_num(hi);
  printf("}\n");
}

static void print_grid(const void *s) {
  const nav_msgs_msg_OccupancyGrid *m = s;
  uint32_t unknown = 0, free_ = 0, occupied = 0, other = 0;
  for (uint32_t i = 0; i < m->data._length; ++i) {
    const int8_t v = m->data._buffer[i];
    if (v == -1) ++unknown;
    else if (v == 0) ++free_;
    else if (v == 100) ++occupied;
    else ++other;
  }
  putchar('{'); print_header(&m->header);
  printf(",\"resolution\":"); json_num(m->info.resolution);
  printf(",\"width\":%" PRIu32 ",\"height\":%" PRIu32, m->info.width, m->info.height);
  printf(",\"origin\":["); json_num(m->info.origin.position.x); putchar(',');
  json_num(m->info.origin.position.y);
  printf("],\"n_data\":%" PRIu32 ",\"unknown\":%" PRIu32 ",\"free\":%" PRIu32
         ",\"occupied\":%" PRIu32 ",\"other\":%" PRIu32 "}\n",
         m->data._length, unknown, free_, occupied, other);
}

static void print_path(const void *s) {
  const nav_msgs_msg_Path *m = s;
  putchar('{'); print_header(&m->header);
  printf(",\"n_poses\":%" PRIu32, m->poses._length);
  if (m->poses._length > 0) {
    const geometry_msgs_msg_Point *a = &m->poses._buffer[0].pose.position;
    const geometry_msgs_msg_Point *b = &m->poses._buffer[m->poses._length - 1].pose.position;
    printf(",\"first\":["); json_num(a->x); putchar(','); json_num(a->y);
    printf("],\"last\":["); json_num(b->x); putchar(','); json_num(b->y);
    printf("],\"pose_frame\":"); json_str(m->poses._buffer[0].header.frame_id);
  }
  printf("}\n");
}

static void print_odom(const void *s) {
  const nav_msgs_msg_Odometry *m = s;
  putchar('{'); print_header(&m->header);
  printf(",\"child_frame_id\":"); json_str(m->child_frame_id);
  printf(",\"x\":"); json_num(m->pose.pose.position.x);
  printf(",\"y\":"); json_num(m->pose.pose.position.y);
  printf(",\"yaw\":"); json_num(yaw_of(&m->pose.pose.orientation));
  printf(",\"v\":"); json_num(m->twist.twist.linear.x);
  printf(",\"w\":"); json_num(m->twist.twist.angular.z);
  printf("}\n");
}

static void print_pose_stamped(const void *s) {
  const geometry_msgs_msg_PoseStamped *m = s;
  putchar('{'); print_header(&m->header);
  printf(",\"x\":"); json_num(m->pose.position.x);
  printf(",\"y\":"); json_num(m->pose.position.y);
  printf(",\"yaw\":"); json_num(yaw_of(&m->pose.orientation));
  printf("}\n");
}

static void print_pose_cov(const void *s) {
  const geometry_msgs_msg_PoseWithCovarianceStamped *m = s;
  putchar('{'); print_header(&m->header);
  printf(",\"x\":"); json_num(m->pose.pose.position.x);
  printf(",\"y\":"); json_num(m->pose.pose.position.y);
  printf(",\"yaw\":"); json_num(yaw_of(&m->pose.pose.orientation));
  printf(",\"cov0\":"); json_num(m->pose.covariance[0]);
  printf(",\"cov35\":"); json_num(m->pose.covariance[35]);
  printf("}\n");
}

/* A particle cloud: its size, the mean position and heading (circular mean) and the standard
 * deviation of x and y. */
static void print_pose_array(const void *s) {
  const geometry_msgs_msg_PoseArray *m = s;
  const uint32_t n = m->poses._length;
  double sx = 0, sy = 0, sxx = 0, syy = 0, sc = 0, ss = 0;
  for (uint32_t i = 0; i < n; ++i) {
    const geometry_msgs_msg_Pose *p = &m->poses._buffer[i];
    const double yaw = yaw_of(&p->orientation);
    sx += p->position.x; sy += p->position.y;
    sxx += p->position.x * p->position.x; syy += p->position.y * p->position.y;
    sc += cos(yaw); ss += sin(yaw);
  }
  putchar('{'); print_header(&m->header);
  printf(",\"n_poses\":%" PRIu32, n);
  if (n > 0) {
    const double mx = sx / n, my = sy / n;
    printf(",\"mean_x\":"); json_num(mx);
    printf(",\"mean_y\":"); json_num(my);
    printf(",\"mean_yaw\":"); json_num(atan2(ss, sc));
    printf(",\"std_x\":"); json_num(sqrt(fmax(0.0, sxx / n - mx * mx)));
    printf(",\"std_y\":"); json_num(sqrt(fmax(0.0, syy / n - my * my)));
  }
  printf("}\n");
}

static void print_status(const void *s) {
  const veer_msgs_msg_SimulationStatus *m = s;
  putchar('{'); print_header(&m->header);
  printf(",\"world\":"); json_str(m->world);
  printf(",\"outcome\":%u,\"reason\":", (unsigned)m->outcome); json_str(m->reason);
  printf(",\"distance_to_goal\":"); json_num(m->distance_to_goal);
  printf(",\"min_clearance\":"); json_num(m->min_clearance);
  printf(",\"path_length\":"); json_num(m->path_length);
  printf("}\n");
}

static void print_log(const void *s) {
  const rcl_interfaces_msg_Log *m = s;
  printf("{\"stamp\":[%" PRId32 ",%" PRIu32 "],\"level\":%u,\"name\":", m->stamp.sec,
         m->stamp.nanosec, (unsigned)m->level);
  json_str(m->name); printf(",\"msg\":"); json_str(m->msg);
  printf(",\"file\":"); json_str(m->file); printf(",\"function\":"); json_str(m->function);
  printf(",\"line\":%" PRIu32 "}\n", m->line);
}

static void print_string(const void *s) {
  const std_msgs_msg_String *m = s;
  printf("{\"data\":"); json_str(m->data); printf("}\n");
}

static void print_clock(const void *s) {
  const rosgraph_msgs_msg_Clock *m = s;
  printf("{\"clock\":[%" PRId32 ",%" PRIu32 "]}\n", m->clock.sec, m->clock.nanosec);
}

static void print_tf(const void *s) {
  const tf2_msgs_msg_TFMessage *m = s;
  printf("{\"transforms\":[");
  for (uint32_t i = 0; i < m->transforms._length; ++i) {
    const geometry_msgs_msg_TransformStamped *t = &m->transforms._buffer[i];
    printf("%s{", i ? "," : ""); print_header(&t->header);
    printf(",\"child_frame_id\":"); json_str(t->child_frame_id);
    printf(",\"x\":"); json_num(t->transform.translation.x);
    printf(",\"y\":"); json_num(t->transform.translation.y);
    printf(",\"yaw\":"); json_num(yaw_of(&t->transform.rotation));
    putchar('}');
  }
  printf("]}\n");
}

static void print_markers(const void *s) {
  const visualization_msgs_msg_MarkerArray *m = s;
  printf("{\"n_markers\":%" PRIu32 "}\n", m->markers._length);
}

static void print_param_event(const void *s) {
  const rcl_interfaces_msg_ParameterEvent *m = s;
  printf("{\"node\":"); json_str(m->node);
  printf(",\"new\":%" PRIu32 ",\"changed\":[", m->new_parameters._length);
  for (uint32_t i = 0; i < m->changed_parameters._length; ++i) {
    printf("%s", i ? "," : ""); json_str(m->changed_parameters._buffer[i].name);
  }
  printf("]}\n");
}

static void print_discovery(const void *s) {
  const rmw_dds_common_msg_ParticipantEntitiesInfo *m = s;
  printf("{\"gid\":"); json_hex(m->gid.data, 16);
  printf(",\"nodes\":[");
  for (uint32_t i = 0; i < m->node_entities_info_seq._length; ++i) {
    const rmw_dds_common_msg_NodeEntitiesInfo *n = &m->node_entities_info_seq._buffer[i];
    printf("%s{\"namespace\":", i ? "," : ""); json_str(n->node_namespace);
    printf(",\"name\":"); json_str(n->node_name);
    printf(",\"readers\":[");
    for (uint32_t k = 0; k < n->reader_gid_seq._length; ++k) {
      if (k) putchar(',');
      json_hex(n->reader_gid_seq._buffer[k].data, 16);
    }
    printf("],\"writers\":[");
    for (uint32_t k = 0; k < n->writer_gid_seq._length; ++k) {
      if (k) putchar(',');
      json_hex(n->writer_gid_seq._buffer[k].data, 16);
    }
    printf("]}");
  }
  printf("]}\n");
}

static const type_entry TYPES[] = {
  {"geometry_msgs/msg/Twist", &geometry_msgs_msg_Twist_desc, print_twist},
  {"geometry_msgs/msg/TwistStamped", &geometry_msgs_msg_TwistStamped_desc, print_twist_stamped},
  {"geometry_msgs/msg/PoseStamped", &geometry_msgs_msg_PoseStamped_desc, print_pose_stamped},
  {"geometry_msgs/msg/PoseWithCovarianceStamped",
   &geometry_msgs_msg_PoseWithCovarianceStamped_desc, print_pose_cov},
  {"geometry_msgs/msg/PoseArray", &geometry_msgs_msg_PoseArray_desc, print_pose_array},
  {"sensor_msgs/msg/LaserScan", &sensor_msgs_msg_LaserScan_desc, print_scan},
  {"nav_msgs/msg/OccupancyGrid", &nav_msgs_msg_OccupancyGrid_desc, print_grid},
  {"nav_msgs/msg/Path", &nav_msgs_msg_Path_desc, print_path},
  {"nav_msgs/msg/Odometry", &nav_msgs_msg_Odometry_desc, print_odom},
  {"veer_msgs/msg/SimulationStatus", &veer_msgs_msg_SimulationStatus_desc, print_status},
  {"rcl_interfaces/msg/Log", &rcl_interfaces_msg_Log_desc, print_log},
  {"rcl_interfaces/msg/ParameterEvent", &rcl_interfaces_msg_ParameterEvent_desc,
   print_param_event},
  {"std_msgs/msg/String", &std_msgs_msg_String_desc, print_string},
  {"rosgraph_msgs/msg/Clock", &rosgraph_msgs_msg_Clock_desc, print_clock},
  {"tf2_msgs/msg/TFMessage", &tf2_msgs_msg_TFMessage_desc, print_tf},
  {"visualization_msgs/msg/MarkerArray", &visualization_msgs_msg_MarkerArray_desc, print_markers},
  {"rmw_dds_common/msg/ParticipantEntitiesInfo", &rmw_dds_common_msg_ParticipantEntitiesInfo_desc,
   print_discovery},
};

/* ------------------------------------------------------------------ DDS helpers */

static dds_entity_t g_participant;
static double g_timeout_s = 30.0;

static void die(const char *what, dds_return_t rc) {
  fprintf(stderr, "veer_cyclone_probe: %s: %s\n", what, dds_strretcode(rc));
  exit(1);
}

static const type_entry *find_type(const char *ros_name) {
  for (size_t i = 0; i < sizeof TYPES / sizeof TYPES[0]; ++i)
    if (strcmp(TYPES[i].ros_name, ros_name) == 0) return &TYPES[i];
  fprintf(stderr, "veer_cyclone_probe: unknown type '%s'\n", ros_name);
  exit(1);
}

/* What the probe allocates for its topics (descriptor copies, names): kept until the
 * participant is deleted, then freed (free_owned), so that LeakSanitizer sees no leak. */
static void *g_owned[64];
static size_t g_nowned;

static void *owned(void *p) {
  if (p == NULL || g_nowned == sizeof g_owned / sizeof g_owned[0]) {
    fprintf(stderr, "veer_cyclone_probe: out of memory or too many topics\n");
    exit(1);
  }
  g_owned[g_nowned++] = p;
  return p;
}

static void free_owned(void) {
  while (g_nowned > 0) free(g_owned[--g_nowned]);
}

/* pkg/msg/Name (or pkg/srv/Name_Request) -> pkg::msg::dds_::Name_ */
static char *dds_type_name(const char *ros_name) {
  char pkg[128], sub[16], name[128];
  if (sscanf(ros_name, "%127[^/]/%15[^/]/%127s", pkg, sub, name) != 3) {
    fprintf(stderr, "veer_cyclone_probe: bad type name '%s'\n", ros_name);
    exit(1);
  }
  char *out = owned(malloc(strlen(ros_name) + 16));
  sprintf(out, "%s::%s::dds_::%s_", pkg, sub, name);
  return out;
}

/* The idlc descriptor under the ROS 2 DDS type name. */
static const dds_topic_descriptor_t *ros_descriptor(const dds_topic_descriptor_t *d,
                                                     const char *ros_name) {
  dds_topic_descriptor_t *c = owned(malloc(sizeof *c));
  memcpy(c, d, sizeof *c);
  const char *name = dds_type_name(ros_name);
  memcpy((char *)c + offsetof(dds_topic_descriptor_t, m_typename), &name, sizeof name);
  return c;
}

static dds_entity_t make_topic(const char *dds_topic, const dds_topic_descriptor_t *d,
                               const char *ros_name) {
  dds_entity_t t = dds_create_topic(g_participant, ros_descriptor(d, ros_name), dds_topic, NULL,
                                    NULL);
  if (t < 0) die("dds_create_topic", t);
  return t;
}

typedef enum { QOS_DEFAULT, QOS_SENSOR, QOS_LATCHED, QOS_DISCOVERY } qos_kind;

/* ROS 2's profiles (ros2-interop.md section 6). */
static dds_qos_t *make_qos(qos_kind k) {
  dds_qos_t *q = dds_create_qos();
  switch (k) {
    case QOS_DEFAULT:
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
      dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 10);
      break;
    case QOS_SENSOR:
      dds_qset_reliability(q, DDS_RELIABILITY_BEST_EFFORT, 0);
      dds_qset_durability(q, DDS_DURABILITY_VOLATILE);
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 5);
      break;
    case QOS_LATCHED:
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
      dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
      dds_qset_history(q, DDS_HISTORY_KEEP_LAST, 1);
      break;
    case QOS_DISCOVERY:
      dds_qset_reliability(q, DDS_RELIABILITY_RELIABLE, DDS_SECS(1));
      dds_qset_durability(q, DDS_DURABILITY_TRANSIENT_LOCAL);
      dds_qset_history(q, DDS_HISTORY_KEEP_ALL, 0);
      break;
  }
  return q;
}

static qos_kind parse_qos(const char *s) {
  if (strcmp(s, "default") == 0) return QOS_DEFAULT;
  if (strcmp(s, "sensor") == 0) return QOS_SENSOR;
  if (strcmp(s, "latched") == 0) return QOS_LATCHED;
  if (strcmp(s, "discovery") == 0) return QOS_DISCOVERY;
  fprintf(stderr, "veer_cyclone_probe: unknown qos '%s'\n", s);
  exit(1);
}

static dds_time_t deadline_from_now(double s) { return dds_time() + (dds_duration_t)(s * 1e9); }

/* /cmd_vel -> rt/cmd_vel */
static char *rt_name(const char *topic) {
  char *out = owned(malloc(strlen(topic) + 4));
  sprintf(out, "rt%s%s", topic[0] == '/' ? "" : "/", topic);
  return out;
}

/* ------------------------------------------------------------------ commands */

static int cmd_echo(const char *topic, const char *type, qos_kind qk, long count, bool raw,
                    bool dds_name) {
  const type_entry *te = find_type(type);
  const char *dds_topic = dds_name ? topic : rt_name(topic);
  dds_entity_t t = make_topic(dds_topic, te->desc, type);
  dds_qos_t *q = make_qos(qk);
  dds_entity_t r = dds_create_reader(g_participant, t, q, NULL);
  if (r < 0) die("dds_create_reader", r);
  dds_delete_qos(q);
  const dds_time_t end = deadline_from_now(g_timeout_s);
  long seen = 0;
  while (dds_time() < end) {
    if (raw) {
      struct ddsi_serdata *sd[8];
      dds_sample_info_t info[8];
      const dds_return_t n = dds_takecdr(r, sd, 8, info, DDS_ANY_STATE);
      if (n < 0) die("dds_takecdr", n);
      for (int i = 0; i < n; ++i) {
        if (info[i].valid_data) {
          const uint32_t size = ddsi_serdata_size(sd[i]);
          uint8_t *buf = malloc(size);
          ddsi_serdata_to_ser(sd[i], 0, size, buf);
          printf("{\"size\":%" PRIu32 ",\"hex\":", size);
          json_hex(buf, size);
          printf("}\n");
          free(buf);
          ++seen;
        }
        ddsi_serdata_unref(sd[i]);
      }
      if (count > 0 && seen >= count) return 0;
      if (n > 0) continue;
    } else {
      void *samples[8] = {NULL};
      dds_sample_info_t info[8];
      const dds_return_t n = dds_take(r, samples, info, 8, 8);
      if (n < 0) die("dds_take", n);
      for (int i = 0; i < n; ++i) {
        if (info[i].valid_data) {
          te->print(samples[i]);
          ++seen;
        }
      }
      if (n > 0) dds_return_loan(r, samples, n);
      if (count > 0 && seen >= count) return 0;
      if (n > 0) continue;
    }
    dds_sleepfor(DDS_MSECS(5));
  }
  return count > 0 ? 2 : 0;
}

static bool wait_matched_writer(dds_entity_t w, uint32_t n, dds_time_t end) {
  while (dds_time() < end) {
    dds_publication_matched_status_t st;
    if (dds_get_publication_matched_status(w, &st) == 0 && st.current_count >= n) return true;
    dds_sleepfor(DDS_MSECS(10));
  }
  return false;
}

static bool wait_matched_reader(dds_entity_t r, uint32_t n, dds_time_t end) {
  while (dds_time() < end) {
    dds_subscription_matched_status_t st;
    if (dds_get_subscription_matched_status(r, &st) == 0 && st.current_count >= n) return true;
    dds_sleepfor(DDS_MSECS(10));
  }
  return false;
}

static void set_pose(geometry_msgs_msg_Pose *p, double x, double y, double yaw) {
  p->position.x = x;
  p->position.y = y;
  p->position.z = 0.0;
  p->orientation.x = 0.0;
  p->orientation.y = 0.0;
  p->orientation.z = sin(0.5 * yaw);
  p->orientation.w = cos(0.5 * yaw);
}

static int cmd_pub(const char *topic, const char *type, double x, double y, double yaw,
                   const char *frame, uint32_t readers, long repeat) {
  const type_entry *te = find_type(type);
  dds_entity_t t = make_topic(rt_name(topic), te->desc, type);
  dds_qos_t *q = make_qos(QOS_DEFAULT);
  dds_entity_t w = dds_create_writer(g_participant, t, q, NULL);
  if (w < 0) die("dds_create_writer", w);
  dds_delete_qos(q);
  const dds_time_t end = deadline_from_now(g_timeout_s);
  if (!wait_matched_writer(w, readers, end)) {
    printf("{\"published\":false,\"reason\":\"fewer than %" PRIu32 " readers matched\"}\n",
           readers);
    return 2;
  }
  for (long k = 0; k < repeat; ++k) {
    if (k > 0) dds_sleepfor(DDS_MSECS(500));
    const dds_time_t now = dds_time();
    builtin_interfaces_msg_Time stamp = {(int32_t)(now / 1000000000), (uint32_t)(now % 1000000000)};
    dds_return_t rc = 0;
    if (strcmp(type, "geometry_msgs/msg/PoseStamped") == 0) {
      geometry_msgs_msg_PoseStamped m;
      memset(&m, 0, sizeof m);
      m.header.stamp = stamp;
      m.header.frame_id = (char *)frame;
      set_pose(&m.pose, x, y, yaw);
      rc = dds_write(w, &m);
    } else if (strcmp(type, "geometry_msgs/msg/PoseWithCovarianceStamped") == 0) {
      geometry_msgs_msg_PoseWithCovarianceStamped m;
      memset(&m, 0, sizeof m);
      m.header.stamp = stamp;
      m.header.frame_id = (char *)frame;
      set_pose(&m.pose.pose, x, y, yaw);
      m.pose.covariance[0] = 0.25;   /* x */
      m.pose.covariance[7] = 0.25;   /* y */
      m.pose.covariance[35] = 0.0685; /* yaw, as RViz's 2D Pose Estimate */
      rc = dds_write(w, &m);
    } else {
      fprintf(stderr, "veer_cyclone_probe: pub supports PoseStamped and PoseWithCovarianceStamped\n");
      return 1;
    }
    if (rc != 0) die("dds_write", rc);
  }
  dds_return_t rc = dds_wait_for_acks(w, DDS_SECS(10));
  printf("{\"published\":true,\"acked\":%s}\n", rc == 0 ? "true" : "false");
  return rc == 0 ? 0 : 2;
}

static int cmd_discovery(long count) {
  dds_entity_t t = make_topic("ros_discovery_info", &rmw_dds_common_msg_ParticipantEntitiesInfo_desc,
                              "rmw_dds_common/msg/ParticipantEntitiesInfo");
  dds_qos_t *q = make_qos(QOS_DISCOVERY);
  dds_entity_t r = dds_create_reader(g_participant, t, q, NULL);
  if (r < 0) die("dds_create_reader", r);
  dds_delete_qos(q);
  const dds_time_t end = deadline_from_now(g_timeout_s);
  long seen = 0;
  while (dds_time() < end) {
    void *samples[8] = {NULL};
    dds_sample_info_t info[8];
    const dds_return_t n = dds_take(r, samples, info, 8, 8);
    if (n < 0) die("dds_take", n);
    for (int i = 0; i < n; ++i) {
      if (!info[i].valid_data) continue;
      print_discovery(samples[i]);
      ++seen;
    }
    if (n > 0) dds_return_loan(r, samples, n);
    if (count > 0 && seen >= count) return 0;
    if (n == 0) dds_sleepfor(DDS_MSECS(10));
  }
  return count > 0 ? 2 : 0;
}

static const char *reliability_name(const dds_qos_t *q) {
  dds_reliability_kind_t k;
  dds_duration_t b;
  if (!dds_qget_reliability(q, &k, &b)) return "unset";
  return k == DDS_RELIABILITY_RELIABLE ? "reliable" : "best_effort";
}

static const char *durability_name(const dds_qos_t *q) {
  dds_durability_kind_t k;
  if (!dds_qget_durability(q, &k)) return "unset";
  switch (k) {
    case DDS_DURABILITY_VOLATILE: return "volatile";
    case DDS_DURABILITY_TRANSIENT_LOCAL: return "transient_local";
    case DDS_DURABILITY_TRANSIENT: return "transient";
    case DDS_DURABILITY_PERSISTENT: return "persistent";
  }
  return "?";
}

static void print_user_data(const dds_qos_t *q) {
  void *ud = NULL;
  size_t sz = 0;
  printf(",\"user_data\":");
  if (dds_qget_userdata(q, &ud, &sz) && ud != NULL) json_hex(ud, sz);
  else printf("null");
  dds_free(ud);
}

/* Prints every remote participant, writer and reader seen, for --timeout seconds. */
static int cmd_endpoints(void) {
  dds_guid_t own;
  dds_get_guid(g_participant, &own);
  dds_entity_t rp = dds_create_reader(g_participant, DDS_BUILTIN_TOPIC_DCPSPARTICIPANT, NULL, NULL);
  dds_entity_t rw = dds_create_reader(g_participant, DDS_BUILTIN_TOPIC_DCPSPUBLICATION, NULL, NULL);
  dds_entity_t rr = dds_create_reader(g_participant, DDS_BUILTIN_TOPIC_DCPSSUBSCRIPTION, NULL, NULL);
  if (rp < 0 || rw < 0 || rr < 0) die("builtin readers", rp < 0 ? rp : rw < 0 ? rw : rr);
  const dds_time_t end = deadline_from_now(g_timeout_s);
  while (dds_time() < end) {
    bool any = false;
    void *samples[16] = {NULL};
    dds_sample_info_t info[16];
    dds_return_t n = dds_take(rp, samples, info, 16, 16);
    for (int i = 0; i < n; ++i) {
      const dds_builtintopic_participant_t *p = samples[i];
      if (!info[i].valid_data || memcmp(p->key.v, own.v, 16) == 0) continue;
      printf("{\"kind\":\"participant\",\"key\":"); json_hex(p->key.v, 16);
      print_user_data(p->qos);
      printf("}\n");
    }
    if (n > 0) { dds_return_loan(rp, samples, n); any = true; }
    for (int pass = 0; pass < 2; ++pass) {
      const dds_entity_t r = pass == 0 ? rw : rr;
      n = dds_take(r, samples, info, 16, 16);
      for (int i = 0; i < n; ++i) {
        const dds_builtintopic_endpoint_t *e = samples[i];
        if (!info[i].valid_data || memcmp(e->participant_key.v, own.v, 16) == 0) continue;
        printf("{\"kind\":\"%s\",\"key\":", pass == 0 ? "writer" : "reader");
        json_hex(e->key.v, 16);
        printf(",\"participant_key\":"); json_hex(e->participant_key.v, 16);
        printf(",\"topic\":"); json_str(e->topic_name);
        printf(",\"type\":"); json_str(e->type_name);
        print_user_data(e->qos);
        printf(",\"reliability\":\"%s\",\"durability\":\"%s\"}\n", reliability_name(e->qos),
               durability_name(e->qos));
      }
      if (n > 0) { dds_return_loan(r, samples, n); any = true; }
    }
    if (!any) dds_sleepfor(DDS_MSECS(20));
  }
  return 0;
}

/* One service call: writes the request until a reply arrives (each attempt 1 s). */
static int call_service(const char *node, const char *service, const char *srv_type,
                        const dds_topic_descriptor_t *req_desc,
                        const dds_topic_descriptor_t *rep_desc, const void *request,
                        void (*print_reply)(const void *)) {
  char rq[512], rr[512], req_type[256], rep_type[256];
  snprintf(rq, sizeof rq, "rq%s/%sRequest", node, service);
  snprintf(rr, sizeof rr, "rr%s/%sReply", node, service);
  snprintf(req_type, sizeof req_type, "%s_Request", srv_type);
  snprintf(rep_type, sizeof rep_type, "%s_Response", srv_type);
  dds_entity_t tq = make_topic(rq, req_desc, req_type);
  dds_entity_t tr = make_topic(rr, rep_desc, rep_type);
  dds_qos_t *q = make_qos(QOS_DEFAULT);
  dds_entity_t r = dds_create_reader(g_participant, tr, q, NULL);
  dds_entity_t w = dds_create_writer(g_participant, tq, q, NULL);
  dds_delete_qos(q);
  if (r < 0 || w < 0) die("service endpoints", r < 0 ? r : w);
  const dds_time_t end = deadline_from_now(g_timeout_s);
  if (!wait_matched_writer(w, 1, end) || !wait_matched_reader(r, 1, end)) {
    printf("{\"replied\":false,\"reason\":\"the service's endpoints were not matched\"}\n");
    return 2;
  }
  int attempts = 0;
  while (dds_time() < end) {
    ++attempts;
    const dds_return_t rc = dds_write(w, request);
    if (rc != 0) die("dds_write", rc);
    const dds_time_t until = dds_time() + DDS_SECS(1);
    while (dds_time() < until) {
      void *samples[1] = {NULL};
      dds_sample_info_t info[1];
      const dds_return_t n = dds_take(r, samples, info, 1, 1);
      if (n < 0) die("dds_take", n);
      if (n > 0 && info[0].valid_data) {
        printf("{\"replied\":true,\"attempts\":%d,\"reply\":", attempts);
        print_reply(samples[0]);
        dds_return_loan(r, samples, n);
        return 0;
      }
      if (n > 0) dds_return_loan(r, samples, n);
      dds_sleepfor(DDS_MSECS(5));
    }
  }
  printf("{\"replied\":false,\"reason\":\"no reply\"}\n");
  return 2;
}

static void print_value(const rcl_interfaces_msg_ParameterValue *v) {
  printf("{\"type\":%u", (unsigned)v->type);
  switch (v->type) {
    case 1: printf(",\"value\":%s", v->bool_value ? "true" : "false"); break;
    case 2: printf(",\"value\":%" PRId64, v->integer_value); break;
    case 3: printf(",\"value\":"); json_num(v->double_value); break;
    case 4: printf(",\"value\":"); json_str(v->string_value); break;
    case 8:
      printf(",\"value\":[");
      for (uint32_t i = 0; i < v->double_array_value._length; ++i) {
        if (i) putchar(',');
        json_num(v->double_array_value._buffer[i]);
      }
      putchar(']');
      break;
    default: break;
  }
  putchar('}');
}

static void print_get_reply(const void *s) {
  const rcl_interfaces_srv_GetParameters_Response *m = s;
  printf("{\"values\":[");
  for (uint32_t i = 0; i < m->values._length; ++i) {
    if (i) putchar(',');
    print_value(&m->values._buffer[i]);
  }
  printf("]}}\n");
}

static void print_set_reply(const void *s) {
  const rcl_interfaces_srv_SetParameters_Response *m = s;
  printf("{\"results\":[");
  for (uint32_t i = 0; i < m->results._length; ++i) {
    printf("%s{\"successful\":%s,\"reason\":", i ? "," : "",
           m->results._buffer[i].successful ? "true" : "false");
    json_str(m->results._buffer[i].reason);
    putchar('}');
  }
  printf("]}}\n");
}

static void print_list_reply(const void *s) {
  const rcl_interfaces_srv_ListParameters_Response *m = s;
  printf("{\"names\":[");
  for (uint32_t i = 0; i < m->result.names._length; ++i) {
    if (i) putchar(',');
    json_str(m->result.names._buffer[i]);
  }
  printf("]}}\n");
}

static int cmd_param_get(const char *node, int n, char **names) {
  rcl_interfaces_srv_GetParameters_Request req;
  memset(&req, 0, sizeof req);
  req.names._length = req.names._maximum = (uint32_t)n;
  req.names._buffer = names;
  return call_service(node, "get_parameters", "rcl_interfaces/srv/GetParameters",
                      &rcl_interfaces_srv_GetParameters_Request_desc,
                      &rcl_interfaces_srv_GetParameters_Response_desc, &req, print_get_reply);
}

static int cmd_param_set(const char *node, const char *name, double value) {
  rcl_interfaces_msg_Parameter p;
  memset(&p, 0, sizeof p);
  p.name = (char *)name;
  p.value.type = 3; /* PARAMETER_DOUBLE */
  p.value.double_value = value;
  p.value.string_value = "";
  rcl_interfaces_srv_SetParameters_Request req;
  memset(&req, 0, sizeof req);
  req.parameters._length = req.parameters._maximum = 1;
  req.parameters._buffer = &p;
  return call_service(node, "set_parameters", "rcl_interfaces/srv/SetParameters",
                      &rcl_interfaces_srv_SetParameters_Request_desc,
                      &rcl_interfaces_srv_SetParameters_Response_desc, &req, print_set_reply);
}

static int cmd_param_list(const char *node) {
  rcl_interfaces_srv_ListParameters_Request req;
  memset(&req, 0, sizeof req);
  req.depth = 0; /* DEPTH_RECURSIVE */
  return call_service(node, "list_parameters", "rcl_interfaces/srv/ListParameters",
                      &rcl_interfaces_srv_ListParameters_Request_desc,
                      &rcl_interfaces_srv_ListParameters_Response_desc, &req, print_list_reply);
}

/* ------------------------------------------------------------------ main */

static void usage(void) {
  fprintf(stderr,
          "usage: veer_cyclone_probe [--timeout S] COMMAND ...\n"
          "  echo TOPIC TYPE [--qos default|sensor|latched|discovery] [--count N] [--raw] [--dds-name]\n"
          "  pub TOPIC TYPE X Y YAW [--frame F] [--readers N] [--repeat N]\n"
          "  discovery [--count N]\n"
          "  endpoints\n"
          "  param-get NODE NAME...\n"
          "  param-set NODE NAME DOUBLE\n"
          "  param-list NODE\n");
  exit(1);
}

int main(int argc, char **argv) {
  setvbuf(stdout, NULL, _IOLBF, 0);
  /* Options anywhere; positionals collected in order. */
  char *pos[64];
  int npos = 0;
  long count = 0;
  bool raw = false, dds_name = false;
  const char *qos = "default", *frame = "map";
  uint32_t readers = 1;
  long repeat = 1;
  for (int i = 1; i < argc; ++i) {
    if (strcmp(argv[i], "--timeout") == 0 && i + 1 < argc) g_timeout_s = atof(argv[++i]);
    else if (strcmp(argv[i], "--count") == 0 && i + 1 < argc) count = atol(argv[++i]);
    else if (strcmp(argv[i], "--qos") == 0 && i + 1 < argc) qos = argv[++i];
    else if (strcmp(argv[i], "--frame") == 0 && i + 1 < argc) frame = argv[++i];
    else if (strcmp(argv[i], "--readers") == 0 && i + 1 < argc) readers = (uint32_t)atol(argv[++i]);
    else if (strcmp(argv[i], "--repeat") == 0 && i + 1 < argc) repeat = atol(argv[++i]);
    else if (strcmp(argv[i], "--raw") == 0) raw = true;
    else if (strcmp(argv[i], "--dds-name") == 0) dds_name = true;
    else if (npos < 64) pos[npos++] = argv[i];
  }
  if (npos < 1) usage();
  const char *env = getenv("ROS_DOMAIN_ID");
  const dds_domainid_t domain = (env && *env) ? (dds_domainid_t)strtoul(env, NULL, 10) : 0;
  g_participant = dds_create_participant(domain, NULL, NULL);
  if (g_participant < 0) die("dds_create_participant", g_participant);
  int rc = 1;
  const char *cmd = pos[0];
  if (strcmp(cmd, "echo") == 0 && npos == 3) {
    rc = cmd_echo(pos[1], pos[2], parse_qos(qos), count, raw, dds_name);
  } else if (strcmp(cmd, "pub") == 0 && npos == 6) {
    rc = cmd_pub(pos[1], pos[2], atof(pos[3]), atof(pos[4]), atof(pos[5]), frame, readers,
                 repeat);
  } else if (strcmp(cmd, "discovery") == 0 && npos == 1) {
    rc = cmd_discovery(count);
  } else if (strcmp(cmd, "endpoints") == 0 && npos == 1) {
    rc = cmd_endpoints();
  } else if (strcmp(cmd, "param-get") == 0 && npos >= 3) {
    rc = cmd_param_get(pos[1], npos - 2, pos + 2);
  } else if (strcmp(cmd, "param-set") == 0 && npos == 4) {
    rc = cmd_param_set(pos[1], pos[2], atof(pos[3]));
  } else if (strcmp(cmd, "param-list") == 0 && npos == 2) {
    rc = cmd_param_list(pos[1]);
  } else {
    usage();
  }
  dds_delete(g_participant);
  free_owned();
  return rc;
}
