<?xml version="1.0" encoding="UTF-8" ?>
<!-- gpipm's default DDS configuration: every process of a session on one machine, over loopback only.
     Used automatically unless CYCLONEDDS_URI is set (or GPIPM_DDS_CONFIG names another file). -->
<CycloneDDS xmlns="https://cdds.io/config">
  <Domain Id="any">
    <General>
      <Interfaces>
        <NetworkInterface name="lo" />
      </Interfaces>
      <!-- Loopback has no multicast flag; discovery goes to unicast peers instead. -->
      <AllowMulticast>false</AllowMulticast>
      <!-- Large UDP datagrams: loopback's MTU is 64 KiB, so big samples need far fewer fragments. -->
      <MaxMessageSize>65000B</MaxMessageSize>
      <FragmentSize>64000B</FragmentSize>
    </General>
    <Discovery>
      <!-- Each process takes a participant index and the peers below are probed on every index's port.
           The default limit (9) caps a machine at 10 processes; 100 is within the 250-port domain gap. -->
      <ParticipantIndex>auto</ParticipantIndex>
      <MaxAutoParticipantIndex>100</MaxAutoParticipantIndex>
      <Peers>
        <Peer address="127.0.0.1" />
      </Peers>
    </Discovery>
    <Internal>
      <!-- Only a maximum: a minimum above net.core.rmem_max would make participant creation fail. -->
      <SocketReceiveBufferSize min="default" max="32MB" />
      <SocketSendBufferSize min="default" max="8MB" />
      <Watermarks>
        <WhcHigh>32MB</WhcHigh>
      </Watermarks>
    </Internal>
  </Domain>
</CycloneDDS>
