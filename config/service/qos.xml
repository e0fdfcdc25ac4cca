<?xml version="1.0" encoding="UTF-8" ?>
<!--
  QoS of the advisory service (tma-advisord, tma-plant, displays). Loaded explicitly by each
  program (dds.qos_file in config/service/*.yaml, or the tools' qos option): Fast DDS 2.9 does
  not apply this file on its own, and only FASTRTPS_DEFAULT_PROFILES_FILE would be honoured.

  Deadline periods are not set here: they equal the update interval divided by the clock rate
  K (SPEC "accelerated clocks"), which the programs compute and set on each endpoint. Readers
  request 1.5 intervals so that scheduling jitter does not report a missed deadline.

  Liveliness: AUTOMATIC with a 1 s lease on every writer, so a display (or tma-plant) sees a
  dead service within about a second whatever the update interval; a live process whose
  loop has stalled is caught instead by the per-aircraft Deadline.

  Resource limits: Fast DDS keeps at most 10 instances by default, which would refuse the
  11th aircraft; the keyed topics' writers (states, advisories) allow 1,000 aircraft at once,
  and writers unregister an aircraft when they dispose it, so a day's traffic does not pile up.
  The service's states reader is shared by every source, and Fast DDS 2.9 has no per-writer
  instance limit on a reader and never frees the instance of a live writer that does not
  unregister it: one writer flooding new ids (issue 22) filled the old 1,000 and every new
  real aircraft was refused from then on. It now allows 16,384 instances, counts what Fast DDS
  refuses or loses (sample_rejected / sample_lost, in ServiceStatus), and is recreated, empty
  and VOLATILE, when the service has taken samples of half that many (the rest is headroom
  for samples not yet taken: a burst of 10,000 ids fits) or Fast DDS refused one
  (src/adapters/dds/endpoints.hpp, recycle_when_full), so it is never full for long; per-source limits on ids are the
  service's (picture.sources in its config). Beside it the service creates, from the same
  profile, a lenient states reader (VOLATILE, infinite liveliness lease, no Deadline; set in
  code, EndpointQos::lenient) that hears the writers this profile cannot match, such as a
  vendor's default (docs/dds-interface.md).

  Transport: UDPv4 only (Fast DDS's default UDP transport and default discovery, which work on
  loopback and with any display that keeps the defaults). Shared memory is left out on
  purpose: after a service is killed (SIGKILL, a crash), its peers keep writing into its
  stale shared-memory port until its participant lease expires, so a restarted service got
  no states for that long (3.3 s measured with the 3 s lease below; 20 s with the default
  lease), against about 0.2 s over UDP. At these data rates UDP costs nothing that matters.
  Data sharing (Fast DDS's zero-copy between processes of one host) is off on every endpoint,
  in code (src/adapters/dds/endpoints.cpp): a peer killed while it held one of its
  interprocess mutexes made the service terminate.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>tma_udp</transport_id>
        <type>UDPv4</type>
      </transport_descriptor>
      <!-- Loopback only: without the white list Fast DDS 2.9 advertises only the host's
           non-loopback addresses, and a client restricted to 127.0.0.1 discovered nothing. -->
      <transport_descriptor>
        <transport_id>tma_udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>

    <!-- dds.network: loopback (the Quick start's; the tools' network option: loopback). Discovery and
         data on 127.0.0.1 only, with 127.0.0.1 as initial peer so that discovery does not
         depend on multicast on the loopback interface. -->
    <participant profile_name="tma_participant_loopback">
      <rtps>
        <name>tma</name>
        <userTransports><transport_id>tma_udp_loopback</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
        </builtin>
      </rtps>
    </participant>

    <!-- dds.network: host (the default; the tools' network option: host): the host's interfaces, unicast
         data and SPDP multicast discovery (Fast DDS's defaults), for sources and displays on
         other machines of the LAN. -->
    <participant profile_name="tma_participant">
      <rtps>
        <name>tma</name>
        <userTransports><transport_id>tma_udp</transport_id></userTransports>
        <useBuiltinTransports>false</useBuiltinTransports>
        <builtin>
          <discovery_config>
            <!-- A killed peer is forgotten after 3 s rather than the 20 s default, so a restarted
                 service does not leave a ghost writer matched for long. -->
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><sec>1</sec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- Aircraft states: the latest per aircraft, kept for late joiners, so a (re)started
         service has the whole picture as soon as it matches the source, not one source
         cycle later. -->
    <data_writer profile_name="tma_states_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>1000</max_samples>
          <max_instances>1000</max_instances>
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
      <!-- Heartbeats every 0.1 s instead of 3 s while samples are unacknowledged: a lost
           sample is repaired that much sooner, and a source that flushes before it exits
           (wait_for_acknowledgments after its last disposals) is not held for seconds. -->
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="tma_states_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>65536</max_samples>
          <max_instances>16384</max_instances>
          <max_samples_per_instance>4</max_samples_per_instance>
          <allocated_samples>256</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- Frame markers of a source that sends in frames (lockstep). The latest is kept for
         late joiners: matching is discovered by each side on its own, so a source that sees
         the service's reader and writes frame 0 may do so before that reader has matched the
         source's writer. A VOLATILE reader then never got frame 0, and both sides waited
         (3 hangs in 30 lockstep runs on a loaded 2-core machine). With TRANSIENT_LOCAL the
         reader gets the marker when it matches; a restarted service likewise gets the frame
         its source waits on. One is enough: a lockstep source writes the next frame only
         after the service has answered this one, and the service skips repeats. -->
    <data_writer profile_name="tma_frames_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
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
      <!-- Heartbeats every 0.1 s: as tma_states_writer. -->
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="tma_frames_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>4</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- Advisories: the latest per aircraft, kept for late joiners (a display that starts
         mid-run shows every current advisory at once). -->
    <data_writer profile_name="tma_advisories_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>1000</max_samples>
          <max_instances>1000</max_instances>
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
      <!-- Heartbeats every 0.1 s: as tma_states_writer. -->
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="tma_advisories_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>1000</max_samples>
          <max_instances>1000</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- Advisories for a recorder (a soak test's log, an analysis tool): every update's
         advisory kept until taken, where a display keeps only the latest per aircraft. -->
    <data_reader profile_name="tma_advisories_recorder">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>64</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>64000</max_samples>
          <max_instances>1000</max_instances>
          <max_samples_per_instance>64</max_samples_per_instance>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- Service status: one per update, the latest kept for late joiners. -->
    <data_writer profile_name="tma_status_writer">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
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
      <!-- Heartbeats every 0.1 s: as tma_states_writer. -->
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>100000000</nanosec></heartbeatPeriod>
      </times>
    </data_writer>
    <data_reader profile_name="tma_status_reader">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>8</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>1</sec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>
  </profiles>
</dds>
