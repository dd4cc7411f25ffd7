# A plain node started under a launch-prefix: a shell that says so, then runs the node's own command line.
launch:
  - node: {pkg: gpipm_system_tests, exec: discovery_peer, name: solo, args: "1 solo 5", required: true,
           launch-prefix: "sh -c 'echo under the prefix: $0 $@; exec \"$0\" \"$@\"'"}
