<?xml version="1.0" encoding="UTF-8" ?>
<!-- Shoal Fast DDS profiles with Fast DDS statistics on (what the statistics flag of shoal run does):
     deploy/profiles/default.xml plus the participant property fastdds.statistics, for
     processes started by hand or by tools that take a profile (docs/monitoring-fastdds.md).
     Keep the rest the same as default.xml.
     Shoal Fast DDS profiles: shared memory between processes of one host, UDPv4 between hosts.
     Endpoint profiles: state (RobotState), command (WheelCommand), info (LocalInfo,
     GroupInfo, Arbitration), run (RunStatus, Scenario, Ready). Resource limits are
     sized for 4096 instances: the 2.9 default of 10 instances silently drops robots.
     No liveliness QoS (AUTOMATIC, infinite lease: nothing periodic) and a 1 s heartbeat
     period: Shoal detects a lost robot by its silence, not by DDS liveliness, and every
     DATA carries a piggybacked heartbeat, so gaps are still repaired at once. With 4 s
     leases, 1 s assertions and a 100 ms heartbeat, 99 processes on two cores spent their
     CPU on that chatter: lockstep lanes-98 reached tick 46 in 130 s; without it, tick 448. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>shm</transport_id>
        <type>SHM</type>
        <segment_size>4194304</segment_size>
        <!-- Descriptors a process's port holds (default 512). The simulator's port takes
             every robot's command each tick: 2 000 robots overflowed it, and each dropped
             sample waited for a heartbeat (1 s) to be repaired. The bare loop of 2 000
             robots at 10 Hz missed 95 % of its commands with 512, none with 8192. -->
        <port_queue_capacity>8192</port_queue_capacity>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>udp</transport_id>
        <type>UDPv4</type>
        <!-- 4 MiB (the kernel caps it at net.core.rmem_max): with the 208 KiB
             default, a hundred participants starting at once overflowed the
             sockets, and every dropped discovery message waited for a resend. -->
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="shoal_participant" is_default_profile="true">
      <rtps>
        <userTransports><transport_id>shm</transport_id><transport_id>udp</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <!-- 120 s: Shoal detects a lost robot by its silence, not by this lease.
                 With 10 s, a Discovery Server starved of CPU by a hundred starting
                 processes dropped clients whose pings came late, then skipped their
                 endpoints ("has no associated participant"), which never matched. -->
            <leaseDuration><sec>120</sec></leaseDuration>
            <leaseAnnouncement><sec>5</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
        <!-- The statistics writers to create: the ';'-separated topic names of
             fastdds/statistics/topic_names.hpp (Fast DDS Monitor shows each). -->
        <propertiesPolicy>
          <properties>
            <property>
              <name>fastdds.statistics</name>
              <value>_fastdds_statistics_history2history_latency;_fastdds_statistics_network_latency;_fastdds_statistics_publication_throughput;_fastdds_statistics_subscription_throughput;_fastdds_statistics_discovered_entity;_fastdds_statistics_physical_data</value>
            </property>
          </properties>
        </propertiesPolicy>
      </rtps>
    </participant>

    <data_writer profile_name="state_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>65536</max_samples>
          <max_instances>4096</max_instances>
          <max_samples_per_instance>8</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <!-- Off: data-sharing segments survive a kill -9 and are not what the
             transports above promise; the SHM transport carries local traffic. -->
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>1</sec><nanosec>0</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="state_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>65536</max_samples>
          <max_instances>4096</max_instances>
          <max_samples_per_instance>8</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <!-- Off: data-sharing segments survive a kill -9 and are not what the
             transports above promise; the SHM transport carries local traffic. -->
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <data_writer profile_name="command_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>65536</max_samples>
          <max_instances>4096</max_instances>
          <max_samples_per_instance>8</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <!-- Off: data-sharing segments survive a kill -9 and are not what the
             transports above promise; the SHM transport carries local traffic. -->
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>1</sec><nanosec>0</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="command_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>65536</max_samples>
          <max_instances>4096</max_instances>
          <max_samples_per_instance>8</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <!-- Off: data-sharing segments survive a kill -9 and are not what the
             transports above promise; the SHM transport carries local traffic. -->
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <data_writer profile_name="info_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>65536</max_samples>
          <max_instances>4096</max_instances>
          <max_samples_per_instance>8</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <!-- Off: data-sharing segments survive a kill -9 and are not what the
             transports above promise; the SHM transport carries local traffic. -->
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>1</sec><nanosec>0</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="info_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>65536</max_samples>
          <max_instances>4096</max_instances>
          <max_samples_per_instance>8</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <!-- Off: data-sharing segments survive a kill -9 and are not what the
             transports above promise; the SHM transport carries local traffic. -->
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <data_writer profile_name="run_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>65536</max_samples>
          <max_instances>4096</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <!-- Off: data-sharing segments survive a kill -9 and are not what the
             transports above promise; the SHM transport carries local traffic. -->
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>1</sec><nanosec>0</nanosec></heartbeatPeriod>
      </times>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_writer>
    <data_reader profile_name="run_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>65536</max_samples>
          <max_instances>4096</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>64</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <!-- Off: data-sharing segments survive a kill -9 and are not what the
             transports above promise; the SHM transport carries local traffic. -->
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <historyMemoryPolicy>PREALLOCATED_WITH_REALLOC</historyMemoryPolicy>
    </data_reader>
    <!-- The QoS of every statistics writer (the name Fast DDS 2.9 looks up):
         reliable, transient local, keep last 10, asynchronous, with room for 4096
         instances; with 2.9's default of 10, a participant's discovery writer keeps
         the events of the first 10 entities it discovers, no more. Push mode, unlike
         the flag's pull mode (fastdds.push_mode false): given here, pull mode left
         the latency and throughput readers of a run all but empty. -->
    <data_writer profile_name="GENERIC_STATISTICS_PROFILE">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>10</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>40960</max_samples>
          <max_instances>4096</max_instances>
          <max_samples_per_instance>10</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <publishMode><kind>ASYNCHRONOUS</kind></publishMode>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
  </profiles>
</dds>
