<?xml version="1.0" encoding="UTF-8"?>
<!-- Fast DDS where the network has no multicast: every participant is a client of the
     discovery server started with `fastdds discovery -i 0 -l 0.0.0.0 -p 11811` (package
     fastdds-tools) at ADDRESS; UDPv4 only. Not tested here (docs/deploy.md). Select it with
     FASTRTPS_DEFAULT_PROFILES_FILE=/etc/viewplan/dds/fastdds-discovery-server.xml, after
     putting the server's IP address in place of 192.0.2.10. -->
<profiles xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <transport_descriptors>
    <transport_descriptor>
      <transport_id>udp</transport_id>
      <type>UDPv4</type>
    </transport_descriptor>
  </transport_descriptors>
  <participant profile_name="viewplan_client" is_default_profile="true">
    <rtps>
      <userTransports>
        <transport_id>udp</transport_id>
      </userTransports>
      <useBuiltinTransports>false</useBuiltinTransports>
      <builtin>
        <discovery_config>
          <discoveryProtocol>CLIENT</discoveryProtocol>
          <discoveryServersList>
            <!-- the GUID prefix of `fastdds discovery -i 0` -->
            <RemoteServer prefix="44.53.00.5f.45.50.52.4f.53.49.4d.41">
              <metatrafficUnicastLocatorList>
                <locator>
                  <udpv4>
                    <address>192.0.2.10</address>
                    <port>11811</port>
                  </udpv4>
                </locator>
              </metatrafficUnicastLocatorList>
            </RemoteServer>
          </discoveryServersList>
        </discovery_config>
      </builtin>
    </rtps>
  </participant>
</profiles>
