<?xml version="1.0"?>
<package format="2">
  <name>artis_ros</name>
  <version>0.1.0</version>
  <description>ROS 1 node of ARTiS: current and next action from a camera topic against a one-shot reference.</description>
  <maintainer email="artis@example.org">ARTiS</maintainer>
  <license>BSD-3-Clause</license>
  <depend>roscpp</depend>
  <depend>image_transport</depend>
  <depend>cv_bridge</depend>
  <depend>sensor_msgs</depend>
  <depend>std_msgs</depend>
  <depend>artis_msgs</depend>
</package>
