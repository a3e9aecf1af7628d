<launch>
  <!-- The headless demo. Grows into the full mission as the simulator, planner and controllers land. -->
  <arg name="map_file" default="$(dirname)/../maps/bookstore.yaml"/>
  <node pkg="tb3_fsr" type="map_server" name="map_server" args="$(arg map_file)" required="true"/>
</launch>
