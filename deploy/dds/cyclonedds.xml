<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS in the compose stack (CYCLONEDDS_URI): the container's network interface,
     discovery by multicast on the compose network and data by unicast (viewplan's default
     for ROS 2's SUBNET range, docs/ros2.md; this file comes after it), no shared memory (off by default in
     Cyclone; it would need an iceoryx RouDi daemon shared by the containers).
     cyclonedds-unicast.xml is the variant for networks without multicast. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface autodetermine="true" multicast="default"/>
      </Interfaces>
      <AllowMulticast>spdp</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>
    </Discovery>
  </Domain>
</CycloneDDS>
