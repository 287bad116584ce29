<?xml version="1.0"?>
<!-- Parkbot dialect: only what has no standard message (docs/protocol.md). Ids 52000-52009,
     unused by common.xml, ardupilotmega.xml and the other dialects node-mavlink ships.
     Used with common.xml; the C++ definitions are comms/include/parkbot/comms/mavlink/messages_parkbot.hpp,
     checked against this file by tests/mavlink (tools/mavlink/parkbot_dialect.js). -->
<mavlink>
  <include>common.xml</include>
  <version>3</version>
  <dialect>52</dialect>
  <messages>
    <message id="52000" name="PARKBOT_FRAME_CLASSIFICATION">
      <description>Classification of one camera frame (the 0.3 m x 0.3 m patch ahead of the robot).</description>
      <field type="uint64_t" name="time_usec" units="us">Frame time, since robot boot.</field>
      <field type="uint32_t" name="frame_index">Camera frame counter.</field>
      <field type="float" name="p_trash">Classifier probability of trash, 0..1.</field>
      <field type="float" name="moving_average">Moving average of the last 10 frame decisions, 0..1.</field>
      <field type="int32_t" name="lat" units="degE7">Latitude of the patch centre (WGS84).</field>
      <field type="int32_t" name="lon" units="degE7">Longitude of the patch centre (WGS84).</field>
      <field type="uint8_t" name="decision">1: trash (p_trash &gt;= threshold), 0: no trash.</field>
      <field type="uint8_t" name="model_id">Classifier in use (0 default).</field>
    </message>
    <message id="52001" name="PARKBOT_DETECTION">
      <description>A detection event: the moving average passed the pickup threshold.</description>
      <field type="uint64_t" name="time_usec" units="us">Event time, since robot boot.</field>
      <field type="uint32_t" name="detection_id">Detection counter of this run (links PARKBOT_PICKUP_RESULT).</field>
      <field type="int32_t" name="lat" units="degE7">Latitude of the item (WGS84).</field>
      <field type="int32_t" name="lon" units="degE7">Longitude of the item (WGS84).</field>
      <field type="float" name="x_m" units="m">East of the field origin.</field>
      <field type="float" name="y_m" units="m">North of the field origin.</field>
      <field type="float" name="confidence">Moving average at the event, 0..1.</field>
      <field type="uint16_t" name="thumbnail_id">Image transfer carrying the JPEG thumbnail (0: none).</field>
    </message>
    <message id="52002" name="PARKBOT_PICKUP_RESULT">
      <description>Outcome of one rake pickup cycle.</description>
      <field type="uint64_t" name="time_usec" units="us">End of the cycle, since robot boot.</field>
      <field type="uint32_t" name="detection_id">The detection this pickup answers.</field>
      <field type="uint32_t" name="duration_ms" units="ms">Cycle duration.</field>
      <field type="int32_t" name="lat" units="degE7">Latitude where the rake acted.</field>
      <field type="int32_t" name="lon" units="degE7">Longitude where the rake acted.</field>
      <field type="uint8_t" name="result">0 picked up, 1 missed, 2 aborted, 3 item too large.</field>
      <field type="uint8_t" name="bin_fill">Bin fill level, percent (255 unknown).</field>
    </message>
    <message id="52003" name="PARKBOT_SIM_TRUTH">
      <description>Simulation only: the simulated world's true state, for scoring (never used by the autonomy).</description>
      <field type="uint64_t" name="time_usec" units="us">Simulated time, since start.</field>
      <field type="int32_t" name="lat" units="degE7">True latitude.</field>
      <field type="int32_t" name="lon" units="degE7">True longitude.</field>
      <field type="float" name="x_m" units="m">True position east of the field origin.</field>
      <field type="float" name="y_m" units="m">True position north of the field origin.</field>
      <field type="float" name="yaw_rad" units="rad">True heading, counter-clockwise from east.</field>
      <field type="float" name="gyro_bias_rad_s" units="rad/s">Current simulated gyro bias.</field>
      <field type="uint16_t" name="items_total">Trash items in the world.</field>
      <field type="uint16_t" name="items_collected">Items in the bin.</field>
      <field type="uint16_t" name="items_driven_over">Items the detection zone has passed over.</field>
      <extensions/>
      <field type="uint16_t" name="items_detected">Of the items driven over, those detected while in view.</field>
      <field type="uint16_t" name="items_picked_of_detected">Of the detected items, those picked up.</field>
      <field type="uint16_t" name="false_detections">Detections with no trash in the camera's patch.</field>
      <field type="uint16_t" name="distractors_picked">Non-trash objects (leaves, twigs, flowers) picked up.</field>
      <field type="float" name="mission_s" units="s">Simulated time from leaving armed to the end of the mission.</field>
      <field type="float" name="position_rms_m" units="m">RMS of the estimated minus the true position during the mission.</field>
      <field type="float" name="crosstrack_rms_m" units="m">RMS distance of the true robot from the path leg it follows, during the mission.</field>
      <field type="float" name="crosstrack_max_m" units="m">Largest such distance.</field>
      <field type="uint8_t" name="mission_done">1 when the mission reached done, 0 when the simulation ended first.</field>
      <field type="float" name="cmd_speed_mps" units="m/s">The drive's commanded forward speed when sampled.</field>
      <field type="float" name="cmd_yaw_rate_radps" units="rad/s">The drive's commanded yaw rate, counter-clockwise.</field>
      <field type="uint64_t" name="monotonic_usec" units="us">The robot computer's CLOCK_MONOTONIC when sampled.</field>
      <field type="uint8_t" name="live">1 a live sample during the run (--truth-rate), 0 the end-of-trial report.</field>
      <field type="uint8_t" name="mission_state">The mission state, as HEARTBEAT custom_mode.</field>
    </message>
    <message id="52004" name="PARKBOT_PLAN_DIGEST">
      <description>The robot's coverage plan digest; the station refuses to start when it differs from its own.</description>
      <field type="uint32_t" name="waypoint_count">Waypoints in the plan.</field>
      <field type="uint32_t" name="free_cells">Free cells of the plan.</field>
      <field type="uint8_t[32]" name="digest">The planner digest as 16 ASCII hex digits, zero padded.</field>
    </message>
    <message id="52005" name="PARKBOT_GNSS_STATUS">
      <description>How fresh the RTK corrections of the robot's GNSS receiver are (no standard message carries this for the primary receiver; GPS_RAW_INT gives fix type and satellites).</description>
      <field type="uint64_t" name="time_usec" units="us">Time of the receiver's latest solution, since robot boot.</field>
      <field type="uint32_t" name="correction_age_ms" units="ms">Age of the newest corrections the receiver has, UINT32_MAX none received or unknown.</field>
      <field type="uint8_t" name="correction_source">0 unknown, 1 relayed by the station (GPS_RTCM_DATA), 2 the robot's own (the receiver's radio; in simulation the simulator's base station).</field>
    </message>
    <message id="52006" name="PARKBOT_CAPTURE_STATUS">
      <description>Dataset capture on the robot: full camera frames saved onboard (never sent over the radio) under the label the station set with the CAP_LABEL parameter.</description>
      <field type="uint64_t" name="time_usec" units="us">Robot time, since boot.</field>
      <field type="uint32_t" name="frames_trash">Frames saved under trash/ in the capture folder (this run and earlier ones).</field>
      <field type="uint32_t" name="frames_no_trash">Frames saved under no-trash/.</field>
      <field type="uint32_t" name="frames_dropped">Frames not saved because the writer was behind, since the robot started.</field>
      <field type="uint32_t" name="free_mb" units="MiB">Free space where the frames go, UINT32_MAX unknown.</field>
      <field type="uint16_t" name="every">One frame saved in this many camera frames.</field>
      <field type="uint8_t" name="label">0 off, 1 trash, 2 no-trash.</field>
      <field type="uint8_t" name="state">0 not enabled on this robot (no capture folder), 1 ready, 2 capturing, 3 stopped by an error (STATUSTEXT says which).</field>
    </message>
  </messages>
</mavlink>
