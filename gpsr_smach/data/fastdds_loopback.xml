<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Fast DDS profile: every participant on this machine's loopback interface only.

  The project's scripts and test harnesses point FASTRTPS_DEFAULT_PROFILES_FILE here
  (gpsr_smach/node/ros_env.py, scripts/_ros_env.sh). On a robot network, point it at a profile
  of your own that names the robot's interfaces, or set it empty to use Fast DDS's defaults
  (see the README, "DDS on loopback").

  - One UDPv4 transport limited to 127.0.0.1, plus shared memory between processes of this
    machine; Fast DDS's built-in transports (UDP on every interface) are off.
  - Discovery is unicast to 127.0.0.1: listening locators and initial peers on loopback,
    and no multicast locator at all.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>gpsr_loopback_udp</transport_id>
        <type>UDPv4</type>
        <!-- unicast discovery tries this many participants per host (Fast DDS: 4): a test
             session runs more than four participants in one domain -->
        <maxInitialPeersRange>32</maxInitialPeersRange>
        <interfaceWhiteList>
          <address>127.0.0.1</address>
        </interfaceWhiteList>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>gpsr_shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="gpsr_loopback_only" is_default_profile="true">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>gpsr_loopback_udp</transport_id>
          <transport_id>gpsr_shm</transport_id>
        </userTransports>
        <builtin>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
        <defaultUnicastLocatorList>
          <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
        </defaultUnicastLocatorList>
      </rtps>
    </participant>
  </profiles>
</dds>
