<launch>
  <!-- The navigator node with config/navigator.yaml: the move_base action, /move_base_simple/goal, /plan. -->
  <node pkg="tb3_fsr" type="navigator" name="navigator" output="screen">
    <rosparam file="$(find tb3_fsr)/config/burger.yaml" command="load"/>
    <rosparam file="$(find tb3_fsr)/config/navigator.yaml" command="load"/>
  </node>
</launch>
