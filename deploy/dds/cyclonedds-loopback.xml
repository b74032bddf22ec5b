<?xml version="1.0" encoding="UTF-8"?>
<!--
  upwash: Cyclone DDS 0.10 configuration that keeps all DDS traffic on this machine.

  Use it by naming it in the environment of every upwash process (upwash-launch
  and deploy/run do this by default):

      export CYCLONEDDS_URI=file://$PWD/deploy/dds/cyclonedds-loopback.xml

  What it does:
    - the loopback interface only, and no multicast at all: discovery is
      unicast to the well-known ports of 127.0.0.1, so it needs no multicast
      route and sends nothing on other interfaces. Keep AllowMulticast false
      (or spdp): Fast DDS 2.9.1 processes abort when several Cyclone readers
      of their topics announce a multicast locator, and upwash-launch refuses
      a mixed-vendor run without it (docs/DDS-NOTES.md, "Foreign participants");
    - participant indices chosen automatically up to 119: with unicast
      discovery each process needs an index, and Cyclone's default maximum of
      9 allows only about 10 processes per host and domain. 119 keeps every
      port inside the domain's port range (7400 + 250 * domain ...).
  Topic QoS comes from upwash itself (common/dds/src/qos.cpp).
-->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo"/>
      </Interfaces>
      <AllowMulticast>false</AllowMulticast>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>119</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1"/>
      </Peers>
    </Discovery>
  </Domain>
</CycloneDDS>
