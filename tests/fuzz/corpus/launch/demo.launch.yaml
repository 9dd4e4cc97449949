# The foundation demo: a talker and a listener component in two processes, talking over
# Fast DDS on /chatter (std_msgs/msg/String). Watch from ROS 2: ros2 topic echo /chatter
launch:
  - arg: {name: rate_hz, default: "2.0", description: "Messages per second of the talker."}
  - arg: {name: message, default: "Hello World", description: "Text of each message."}
  - node:
      pkg: veer_runtime
      plugin: veer_demo::Talker
      name: talker
      param:
        - from: $(dirname)/../params/demo.yaml
        - name: rate_hz
          value: $(var rate_hz)
        - name: message
          value: $(var message)
  - node:
      pkg: veer_runtime
      plugin: veer_demo::Listener
      name: listener
      param:
        - from: $(dirname)/../params/demo.yaml
