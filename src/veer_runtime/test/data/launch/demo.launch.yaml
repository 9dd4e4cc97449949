# The demo: a talker in a container, a listener alone, a helper program, an include.
launch:
  - arg: {name: rate, default: "10.0", description: "talker rate in Hz"}
  - arg: {name: robot, default: "$(env VEER_TEST_UNSET_VARIABLE bot)"}
  - let: {name: params, value: "$(dirname)/../params/demo.yaml"}
  - set_env: {name: ROS_DOMAIN_ID, value: "7"}
  - node_container:
      pkg: veer_runtime
      exec: component_container
      name: demo_container
      namespace: ""
      composable_node:
        - pkg: veer_runtime
          plugin: veer_demo::Talker
          name: talker
          namespace: ""
          param:
            - from: $(var params)
            - name: rate_hz
              value: $(var rate)
            - name: greeting
              value: "5"
            - name: weights
              value: [1, $(var rate)]
          remap:
            - from: /chatter
              to: /talk
  - node:
      pkg: veer_runtime
      plugin: veer_demo::Listener
      name: listener
      namespace: robots/$(var robot)
      param:
        - name: topic
          value: /talk
      remap:
        - {from: /chatter, to: /talk}
      env:
        - {name: VEER_LOG, value: debug}
  - executable: {cmd: "echo 'hello world' $(var robot)", name: greeter, args: "-n"}
  - include:
      file: "$(dirname)/other.launch.yaml"
      arg: [{name: rate, value: "5"}]
