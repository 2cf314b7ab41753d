<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS in the compose stack (FASTRTPS_DEFAULT_PROFILES_FILE): UDPv4 only. Fast DDS
     uses shared memory between processes of one host by default; containers that do not
     share IPC then discover each other but receive nothing (docs/deploy.md).
     fastdds-discovery-server.xml is the variant for networks without multicast. -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>udp</transport_id>
      <type>UDPv4</type>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="viewplan" is_default_profile="true">
    <rtps>
      <userTransports>
        <transport_id>udp</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
