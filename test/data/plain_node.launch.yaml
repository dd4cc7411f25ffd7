# A plain executable (not a component) that finishes its job: the launch ends with it, cleanly.
launch:
  - node: {pkg: gpipm_system_tests, exec: discovery_peer, name: solo, args: "1 solo 5", required: true}
