# Parameters of the talker/listener demo (ROS 2 parameterer, case 1: the wgights of     a: [0, 2, 3]
 , c:time:rld"
