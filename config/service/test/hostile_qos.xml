<?xml version="1.0" encoding="UTF-8" ?>
<!--
  A hostile or broken third-party source for the DDS tests (tests/service, issue 22): a
  participant of its own whose states writers keep every instance they ever wrote (no
  resource limits) and never unregister, as a flooding vendor's feed would. Matched by the
  service's states reader (RELIABLE, TRANSIENT_LOCAL, the liveliness lease and Deadline the
  reader asks for).

  Intra-process delivery off: this participant lives in the test process beside the test's
  display participant, and with Fast DDS's default (FULL) deleting the hostile writers
  deadlocked now and then on a loaded machine (the writer-liveliness listener, delivering
  within the process, waited on the discovery mutex while a writer's destructor waited on
  the event thread; seen with gdb, the test hung until killed). The setting is the
  process's, from when this file is loaded on; over UDP both peers work as any two hosts'.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <library_settings>
    <intraprocess_delivery>OFF</intraprocess_delivery>
  </library_settings>
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>hostile_udp</transport_id>
        <type>UDPv4</type>
        <!-- On 127.0.0.1, as the service of config/service/test/advisord.yaml (network: loopback). -->
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="tma_hostile_participant">
      <rtps>
        <name>hostile</name>
        <userTransports><transport_id>hostile_udp</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>
    <data_writer profile_name="tma_hostile_states_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>0</max_samples>
          <max_instances>0</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec></lease_duration>
          <announcement_period><nanosec>250000000</nanosec></announcement_period>
        </liveliness>
      </qos>
    </data_writer>
  </profiles>
</dds>
