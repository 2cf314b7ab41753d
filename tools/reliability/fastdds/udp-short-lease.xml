<?xml version="1.0" encoding="UTF-8"?>
<!-- A variant measured for docs/reliability.md (restarts on Fast DDS 2.9.1): UDPv4 only,
     as deploy/dds/fastdds.xml, and a participant lease of 3 s (announced every 1 s) instead
     of the default 20 s (3 s), so that a killed participant is dropped by the others well
     inside the services' 10 s stall limit. -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>udp</transport_id>
      <type>UDPv4</type>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="viewplan" is_default_profile="true">
    <rtps>
      <builtin>
        <discovery_config>
          <leaseDuration><sec>3</sec></leaseDuration>
          <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
        </discovery_config>
      </builtin>
      <userTransports>
        <transport_id>udp</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
    </rtps>
  </participant>
</profiles>
