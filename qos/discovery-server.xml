<?xml version="1.0" encoding="UTF-8" ?>
<!--
  The discovery server `tether launch` starts for `discovery: {mode: server}`, as a template:
  the launcher fills in the server host's address and port and hands the result to
  `fast-discovery-server -x` (the same tool `fastdds discovery` wraps). The server must bind to
  that interface only, like every client: a server with Fast DDS's default transports turns a
  client address that is local to it into 127.0.0.1, where a client bound to its interface
  never hears it. The prefix is server id 0's, which the clients expect.
-->
<dds xmlns="http://www.eprosima.com/XMLSchemas/fastRTPS_Profiles">
  <profiles>
    <transport_descriptors>
      <transport_descriptor>
        <transport_id>udp_host</transport_id>
        <type>UDPv4</type>
        <interfaceWhiteList><address>@ADDRESS@</address></interfaceWhiteList>
      </transport_descriptor>
    </transport_descriptors>
    <participant profile_name="tether_discovery_server" is_default_profile="true">
      <rtps>
        <prefix>44.53.00.5f.45.50.52.4f.53.49.4d.41</prefix>
        <useBuiltinTransports>false</useBuiltinTransports>
        <userTransports><transport_id>udp_host</transport_id></userTransports>
        <builtin>
          <discovery_config><discoveryProtocol>SERVER</discoveryProtocol></discovery_config>
          <metatrafficUnicastLocatorList>
            <locator><udpv4><address>@ADDRESS@</address><port>@PORT@</port></udpv4></locator>
          </metatrafficUnicastLocatorList>
        </builtin>
      </rtps>
    </participant>
  </profiles>
</dds>
