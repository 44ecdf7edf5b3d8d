<?xml version="1.0" encoding="UTF-8" ?>
<!-- The Fast DDS Discovery Server `shoal run` starts (fast-discovery-server -x):
     UDPv4 with 4 MiB socket buffers. Every client sends it its endpoints at
     start-up; with the 208 KiB default a hundred clients overflowed its socket.
     Its id, address and port come from the command line. -->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>udp</transport_id>
        <type>UDPv4</type>
        <sendBufferSize>4194304</sendBufferSize>
        <receiveBufferSize>4194304</receiveBufferSize>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="shoal_discovery_server" is_default_profile="true">
      <rtps>
        <userTransports><transport_id>udp</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <discoveryProtocol>SERVER</discoveryProtocol>
            <!-- As the clients' (default.xml): long enough that a server or a
                 client starved of CPU at start-up is not dropped. -->
            <leaseDuration><sec>120</sec></leaseDuration>
            <leaseAnnouncement><sec>5</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
