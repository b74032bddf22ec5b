<?xml version="1.0" encoding="UTF-8"?>
<!--
  upwash: Fast DDS 2.9 profile that keeps all DDS traffic on this machine.

  Use it by naming it in the environment of every upwash process (upwash-launch
  and deploy/run do this by default):

      export FASTRTPS_DEFAULT_PROFILES_FILE=$PWD/deploy/dds/fastdds-loopback.xml

  What it does:
    - no builtin transports (they would use every interface and multicast);
    - UDPv4 restricted to 127.0.0.1 (interface whitelist), for discovery and
      as a fallback for data;
    - no shared memory (SHM) transport, though it is faster (paper-3uav lockstep 1,676 against
      1,405 ticks/s, one run each, 2026-12-18): a process restarted after a kill -9 (the faults
      of docs/PROTOCOL.md) takes its predecessor's participant id and SHM port, and its peers'
      writers then failed to deliver to it, now and then, until the run stalled (1 in 8 restarts
      here; 0 in 8 over UDP). The transport stays declared below for anyone who runs without
      restarts and wants the speed: add it to userTransports.
    - discovery by unicast to 127.0.0.1 (initial peer) and no multicast
      locators at all, so it needs no multicast route and sends nothing to
      239.255.0.1. Without the initial peer the whitelist alone still sends
      discovery to 239.255.0.1.
    - maxInitialPeersRange 120: discovery probes the well-known ports of
      participant ids 0..119 on 127.0.0.1, enough for ~80 participants per
      domain (the default of 4 would find only the first few processes).
  A killed process can leave SHM segments in /dev/shm; `fastdds shm clean`
  removes them. Topic QoS comes from upwash itself (common/dds/src/qos.cpp)
  and overrides any data_writer/data_reader profile here.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>upwash_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
        <maxInitialPeersRange>120</maxInitialPeersRange>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>upwash_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
    </transport_descriptors>

    <participant profile_name="upwash_loopback" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>upwash_udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <!-- Discovery traffic: unicast on loopback only, no multicast locator. -->
          <metatrafficUnicastLocatorList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator>
              <udpv4>
                <address>127.0.0.1</address>
              </udpv4>
            </locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
