#include "veer_runtime/qos.hpp"

#include <gtest/gtest.h>

#include <fastdds/dds/publisher/qos/DataWriterQos.hpp>
#include <fastdds/dds/subscriber/qos/DataReaderQos.hpp>

namespace veer {

namespace dds = eprosima::fastdds::dds;

// The profiles of ros2-interop.md section 6 (rmw/qos_profiles.h, tf2_ros, rcl).
TEST(QoS, ProfilesMatchRos2Jazzy) {
  const QoS d = qos::default_profile();
  EXPECT_EQ(d.reliability, Reliability::Reliable);
  EXPECT_EQ(d.durability, Durability::Volatile);
  EXPECT_EQ(d.history, History::KeepLast);
  EXPECT_EQ(d.depth, 10u);

  const QoS s = qos::sensor_data();
  EXPECT_EQ(s.reliability, Reliability::BestEffort);
  EXPECT_EQ(s.durability, Durability::Volatile);
  EXPECT_EQ(s.depth, 5u);

  EXPECT_EQ(qos::parameters().depth, 1000u);
  EXPECT_EQ(qos::parameter_events().depth, 1000u);
  EXPECT_EQ(qos::services_default(), qos::default_profile());

  const QoS m = qos::map();
  EXPECT_EQ(m.reliability, Reliability::Reliable);
  EXPECT_EQ(m.durability, Durability::TransientLocal);
  EXPECT_EQ(m.depth, 1u);

  EXPECT_EQ(qos::tf().depth, 100u);
  EXPECT_EQ(qos::tf().durability, Durability::Volatile);
  EXPECT_EQ(qos::tf_static().durability, Durability::TransientLocal);
  EXPECT_EQ(qos::tf_static().depth, 1u);

  EXPECT_EQ(qos::clock().reliability, Reliability::BestEffort);
  EXPECT_EQ(qos::clock().depth, 1u);

  const QoS r = qos::rosout();
  EXPECT_EQ(r.depth, 1000u);
  EXPECT_EQ(r.durability, Durability::TransientLocal);
  EXPECT_EQ(r.lifespan, Duration::from_seconds(10));

  EXPECT_EQ(qos::discovery_info().durability, Durability::TransientLocal);
  EXPECT_EQ(qos::discovery_info().depth, 1u);
}

TEST(QoS, RequestedVersusOffered) {
  EXPECT_TRUE(QoS::compatible(qos::default_profile(), qos::sensor_data()));
  EXPECT_FALSE(QoS::compatible(qos::sensor_data(), qos::default_profile()));
  EXPECT_FALSE(QoS::compatible(qos::default_profile(), qos::map()));
  EXPECT_TRUE(QoS::compatible(qos::map(), qos::default_profile()));
}

TEST(QoS, MapsToDdsAsRmwFastrtps) {
  dds::DataWriterQos w;
  to_writer_qos(qos::map(), w);
  EXPECT_EQ(w.reliability().kind, dds::RELIABLE_RELIABILITY_QOS);
  EXPECT_EQ(w.durability().kind, dds::TRANSIENT_LOCAL_DURABILITY_QOS);
  EXPECT_EQ(w.history().kind, dds::KEEP_LAST_HISTORY_QOS);
  EXPECT_EQ(w.history().depth, 1);
  EXPECT_EQ(w.data_sharing().kind(), dds::OFF);
  EXPECT_EQ(w.publish_mode().kind, dds::SYNCHRONOUS_PUBLISH_MODE);
  EXPECT_EQ(w.endpoint().history_memory_policy,
            eprosima::fastrtps::rtps::PREALLOCATED_WITH_REALLOC_MEMORY_MODE);
  // No XCDR2 announced: that would break matching with Jazzy readers.
  EXPECT_TRUE(w.representation().m_value.empty());

  dds::DataReaderQos r;
  to_reader_qos(qos::sensor_data(), r);
  EXPECT_EQ(r.reliability().kind, dds::BEST_EFFORT_RELIABILITY_QOS);
  EXPECT_EQ(r.durability().kind, dds::VOLATILE_DURABILITY_QOS);
  EXPECT_EQ(r.history().depth, 5);
  EXPECT_EQ(r.data_sharing().kind(), dds::OFF);

  dds::DataWriterQos rosout;
  to_writer_qos(qos::rosout(), rosout);
  EXPECT_EQ(rosout.lifespan().duration.seconds, 10);
}

}  // namespace veer
