<!-- artis_ros on a camera topic.
     roslaunch artis_ros.launch reference:=/data/ref.h5 ref_labels:=/data/ref.csv
                                actions:=/data/actions.txt image:=/camera/image_raw -->
<launch>
  <arg name="reference"/>
  <arg name="ref_labels"/>
  <arg name="actions" default=""/>
  <arg name="image" default="/camera/image_raw"/>
  <arg name="method" default="fhdof"/>
  <arg name="fps" default="30"/>
  <arg name="ref_video" default=""/>
  <arg name="queue_size" default="1"/>
  <!-- method track: also the step fixed_lag frames back, smoothed (0: off) -->
  <arg name="fixed_lag" default="0"/>
  <node pkg="artis_ros" type="artis_ros" name="artis" output="screen">
    <remap from="image" to="$(arg image)"/>
    <param name="reference" value="$(arg reference)"/>
    <param name="ref_labels" value="$(arg ref_labels)"/>
    <param name="actions" value="$(arg actions)"/>
    <param name="method" value="$(arg method)"/>
    <param name="fps" value="$(arg fps)"/>
    <param name="ref_video" value="$(arg ref_video)"/>
    <param name="queue_size" value="$(arg queue_size)"/>
    <param name="track/fixed_lag" value="$(arg fixed_lag)"/>
    <!-- Any other option of the step tracker by its name under track/
         (artis_online's - -track.* flags), e.g.
         <rosparam ns="track">{confidence: agreement, emission: {beta: 0.5}}</rosparam>
         and the track method's stack (artis_match's - -features.stack.*):
         <rosparam ns="features/stack">{methods: "cnn,hofmbh,hands", weights: [1, 1, 0.5]}</rosparam> -->
    <param name="hysteresis" value="5"/>
    <param name="min_confidence" value="0.0"/>
    <param name="next_rule" value="first_pending"/>
  </node>
</launch>
