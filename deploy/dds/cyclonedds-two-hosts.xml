<?xml version="1.0" encoding="UTF-8"?>
<!-- Cyclone DDS across two hosts without multicast (docs/deploy.md): discovery by unicast
     to the two hosts' addresses, which Cyclone takes from the environment of every
     process: VIEWPLAN_HOST_A and VIEWPLAN_HOST_B. Tested (test network_two_hosts: two
     network namespaces with a router between them and multicast off on every link).
     Select it with CYCLONEDDS_URI=file:///etc/viewplan/dds/cyclonedds-two-hosts.xml. -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>30</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="${VIEWPLAN_HOST_A}"/>
        <Peer address="${VIEWPLAN_HOST_B}"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
