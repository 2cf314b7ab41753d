<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS where the network has no multicast: discovery by unicast to the listed
     peers (the compose service names on one host; the hosts' addresses across hosts).
     Not tested here (docs/deploy.md). Select it with
     CYCLONEDDS_URI=file:///etc/viewplan/dds/cyclonedds-unicast.xml. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="supervisor"/>
        <Peer address="world"/>
        <Peer address="camera-wide"/>
        <Peer address="camera-tele"/>
        <Peer address="estimator"/>
        <Peer address="planner-1"/>
        <Peer address="planner-2"/>
        <Peer address="recorder"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
