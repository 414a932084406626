<?xml version="1.0" encoding="UTF-8" ?>
<!--
  Tether's QoS, the only place where it is defined. Deployments name these profiles;
  component code never sets QoS. Data sharing is off everywhere: it bypasses the transport a
  participant profile chooses (so a UDP-only profile would not be UDP-only), and a process
  killed with -9 leaves its segments in /dev/shm, where `fastdds shm clean` does not look.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <!-- UDP bound to loopback only; enough initial-peer ports for every participant of a run
           (the default of 4 leaves participants 5 and 6 unconnected). -->
      <transport_descriptor>
        <transport_id>udp_loopback</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>127.0.0.1</address></interfaceWhiteList>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
      <transport_descriptor>
        <transport_id>shm</transport_id>
        <type>SHM</type>
      </transport_descriptor>
      <!-- UDP for real networks. Fast DDS 2.9 whitelists interfaces by address, which a shared
           file cannot know: the deployment's dds.interface_address is added at run time. -->
      <transport_descriptor>
        <transport_id>udp_lan</transport_id>
        <type>UDPv4</type>
        <maxInitialPeersRange>32</maxInitialPeersRange>
      </transport_descriptor>
    </transport_descriptors>

    <!-- Default: everything stays on 127.0.0.1 and /dev/shm. Builtin transports off, UDP
         whitelisted to loopback, an initial peer on loopback and an explicit metatraffic
         unicast locator (which turns multicast discovery off). The participant lease is short
         so a killed peer is unmatched in seconds, not the default 20 s. -->
    <participant profile_name="loopback">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>shm</transport_id>
          <transport_id>udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>

    <!-- Loopback over UDP only: no /dev/shm segments at all (tests that kill -9 use it). -->
    <participant profile_name="loopback_udp">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>udp_loopback</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
          <initialPeersList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </initialPeersList>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>127.0.0.1</address></udpv4></locator>
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>

    <!-- Loopback over shared memory only: one host, no socket at all. Each sample is sent
         once (SHM + UDP sends best-effort samples on both). -->
    <participant profile_name="loopback_shm">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>shm</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- A real network: UDP on the interface named by dds.interface_address, multicast
         discovery on it. Never used by the tests or the default deployment. -->
    <participant profile_name="lan">
      <rtps>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports>
          <transport_id>udp_lan</transport_id>
        </userTransports>
        <builtin>
          <discovery_config>
            <leaseDuration><sec>3</sec></leaseDuration>
            <leaseAnnouncement><nanosec>500000000</nanosec></leaseAnnouncement>
          </discovery_config>
        </builtin>
      </rtps>
    </participant>

    <!-- Periodic state, force and command topics at 1 kHz: best effort, keep last 1. The
         deadline is 3 periods in effect: 2.9.1 rounds the deadline timer down to whole
         milliseconds, so 4 ms acts as about 3 ms (2 ms gave 3-7 % false misses at 1 kHz).
         Liveliness is automatic with a 100 ms lease. -->
    <data_writer profile_name="periodic">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
        <deadline><period><sec>0</sec><nanosec>4000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>100000000</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>25000000</nanosec></announcement_period>
        </liveliness>
      </qos>
    </data_writer>
    <data_reader profile_name="periodic">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
        <deadline><period><sec>0</sec><nanosec>4000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>100000000</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- The relay's delayed copies: periodic only on average (arrivals follow the delay
         profile, and a held stream pauses when the delay rises), so a 10 ms deadline flags
         a dead relay without counting the profile's own gaps as misses. -->
    <data_writer profile_name="delayed">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
        <deadline><period><sec>0</sec><nanosec>10000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>100000000</nanosec></lease_duration>
          <announcement_period><sec>0</sec><nanosec>25000000</nanosec></announcement_period>
        </liveliness>
      </qos>
    </data_writer>
    <data_reader profile_name="delayed">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
        <deadline><period><sec>0</sec><nanosec>10000000</nanosec></period></deadline>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>100000000</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>

    <!-- Events and health: reliable and transient local, so a late joiner sees the last
         state of every component (the health type is keyed by component name).
         The writer's resource limits bound its history to two samples. With KEEP_LAST 1
         alone, Fast DDS 2.9.1 now and then kept one old sample in a health writer's history
         for good; every heartbeat (3 s) then carried a GAP from that sample to the newest,
         and every reader walked it one sequence number at a time in its receive thread. At
         10 Hz that grew by 30 numbers every 3 s: after 25 minutes each GAP cost 2-3 ms of
         CPU in every process at once, under SCHED_FIFO, and stalled every loop on the
         machine (docs/results/soak-1h.md). A full history evicts its oldest sample first. -->
    <data_writer profile_name="event">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
        <resourceLimitsQos>
          <max_samples>2</max_samples>
          <max_instances>2</max_instances>
          <max_samples_per_instance>1</max_samples_per_instance>
          <allocated_samples>2</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_writer>
    <data_reader profile_name="event">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>1</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>TRANSIENT_LOCAL</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
    </data_reader>
    <!-- `tether run --lockstep`: every port's topic. Nothing may be lost or superseded (a step
         waits for its inputs' ticks), so reliable and keep-all. A process runs at most 1100
         ticks ahead of its consumers (runtime/dds/participant_app.cpp): the writer holds 4096
         unacknowledged samples and a reader 8192 untaken ones, so neither fills (a full
         writer refuses the sample, and the run then fails naming it). No deadline and no liveliness
         lease: a lockstep run has no period; a dead peer is seen by the step that waits for it
         (10 s). Heartbeats every 10 ms and no NACK delays, so a datagram lost on loopback is
         repaired in milliseconds instead of Fast DDS's default 3 s heartbeat. -->
    <data_writer profile_name="lockstep">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>4096</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>4096</max_samples_per_instance>
          <allocated_samples>256</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability>
          <kind>RELIABLE</kind>
          <max_blocking_time><sec>10</sec><nanosec>0</nanosec></max_blocking_time>
        </reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatPeriod><sec>0</sec><nanosec>10000000</nanosec></heartbeatPeriod>
        <nackResponseDelay><sec>0</sec><nanosec>0</nanosec></nackResponseDelay>
      </times>
    </data_writer>
    <data_reader profile_name="lockstep">
      <topic>
        <historyQos><kind>KEEP_ALL</kind></historyQos>
        <resourceLimitsQos>
          <max_samples>8192</max_samples>
          <max_instances>1</max_instances>
          <max_samples_per_instance>8192</max_samples_per_instance>
          <allocated_samples>256</allocated_samples>
        </resourceLimitsQos>
      </topic>
      <qos>
        <reliability><kind>RELIABLE</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
      </qos>
      <times>
        <heartbeatResponseDelay><sec>0</sec><nanosec>0</nanosec></heartbeatResponseDelay>
      </times>
    </data_reader>
    <!-- `tether monitor` reads the periodic topics with this: the same best effort and
         liveliness lease as "periodic" (a dead component shows as lost after 100 ms), no
         deadline, and a deep history, so a monitor descheduled for a few ms (it runs at normal
         priority beside six SCHED_FIFO loops) catches up instead of keeping only the newest
         sample. The components' own readers keep the newest only, as control needs. -->
    <data_reader profile_name="monitor">
      <topic>
        <historyQos><kind>KEEP_LAST</kind><depth>512</depth></historyQos>
      </topic>
      <qos>
        <reliability><kind>BEST_EFFORT</kind></reliability>
        <durability><kind>VOLATILE</kind></durability>
        <data_sharing><kind>OFF</kind></data_sharing>
        <liveliness>
          <kind>AUTOMATIC</kind>
          <lease_duration><sec>0</sec><nanosec>100000000</nanosec></lease_duration>
        </liveliness>
      </qos>
    </data_reader>
  </profiles>
</dds>
