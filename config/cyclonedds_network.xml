<?xml version="1.0" encoding="UTF-8" ?>
<!-- gpipm's DDS configuration for a session spread over several hosts on one network.
     Chosen by a launch file's `dds:=network` argument (it sets GPIPM_DDS_CONFIG for every process).
     Environment, read by Cyclone when a process starts:
       GPIPM_DDS_INTERFACE  the one interface DDS uses (default gpipm0, the link of a test namespace host);
                            nothing goes out of any other interface
       GPIPM_DDS_PEERS      optional unicast peer for networks without multicast (default: this host's loopback,
                            which only adds local processes) -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="${GPIPM_DDS_INTERFACE:-gpipm0}" />
      </Interfaces>
      <!-- Discovery by multicast on that interface; the data itself goes unicast to each reader's host. -->
      <AllowMulticast>spdp</AllowMulticast>
      <!-- Cyclone's datagram size; the kernel splits it to the link's MTU (1500 on Ethernet and the test links). -->
      <MaxMessageSize>14720B</MaxMessageSize>
      <FragmentSize>8000B</FragmentSize>
    </General>
    <Discovery>
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>100</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="${GPIPM_DDS_PEERS:-127.0.0.1}" />
      </Peers>
      <!-- A host that rejoins is found again within a second, and a host that is gone is declared lost
           within the lease: subscriptions then report the loss (liveliness) and the coordinator pauses. -->
      <SPDPInterval>1s</SPDPInterval>
      <LeaseDuration>3s</LeaseDuration>
    </Discovery>
    <Internal>
      <SocketReceiveBufferSize min="default" max="32MB" />
      <SocketSendBufferSize min="default" max="8MB" />
      <Watermarks>
        <WhcHigh>32MB</WhcHigh>
      </Watermarks>
    </Internal>
  </Domain>
</CycloneDDS>
