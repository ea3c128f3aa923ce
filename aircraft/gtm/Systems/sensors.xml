<?xml version="1.0"?>
<!--
  The flight-control computer's instruments: body rates (the inertial unit), angle of attack and
  sideslip (air-data vanes) and bank (the inertial unit), each measured as

      measured = truth + std * n + bias,      n ~ N(0, 1) white, one draw per step

  so that JSBSim alone flies them. The unit noise n is a JSBSim <sensor> (Gaussian, absolute,
  amplitude 1) on a constant zero, with its own seed (property <sensor>/randomseed); its amplitude
  is fixed when the aircraft loads, so the standard deviation is a gain read from a property
  and the bias a summed property: both can be set at run time, and 0 and 0 give the truth
  exactly. A scenario's [sensors] table (sensors.model = "gtm_t2": GTM DesignSim's T2 figures)
  writes them after the trim, with sensors/enabled = 1; otherwise the channel does not run.

  Inputs   sensors/enabled                       1: the channel runs (default 0)
           sensors/<signal>/noise-std-<unit>     standard deviation (default 0)
           sensors/<signal>/bias-<unit>          bias (default 0)
           sensors/<signal>/unit-noise/randomseed the seed of the signal's noise
  Outputs  sensors/<signal>-<unit>               the measurement
  Signals  p, q, r (rad_sec); alpha, beta, phi (rad)

  Timing: JSBSim runs the flight-control system after it integrates the state and before its
  auxiliary model computes alpha and beta, so after a step the measured rates and bank are of
  that step's state and the measured alpha and beta of the step before (one frame, 1/rate_hz, of
  sensor delay; a test checks both).
-->
<system name="sensors">
  <property value="0">sensors/enabled</property>
  <property value="0.0">sensors/zero</property>
  <property value="0.0">sensors/p/noise-std-rad_sec</property>
  <property value="0.0">sensors/p/bias-rad_sec</property>
  <property value="0.0">sensors/q/noise-std-rad_sec</property>
  <property value="0.0">sensors/q/bias-rad_sec</property>
  <property value="0.0">sensors/r/noise-std-rad_sec</property>
  <property value="0.0">sensors/r/bias-rad_sec</property>
  <property value="0.0">sensors/alpha/noise-std-rad</property>
  <property value="0.0">sensors/alpha/bias-rad</property>
  <property value="0.0">sensors/beta/noise-std-rad</property>
  <property value="0.0">sensors/beta/bias-rad</property>
  <property value="0.0">sensors/phi/noise-std-rad</property>
  <property value="0.0">sensors/phi/bias-rad</property>

  <channel name="Instruments" execute="sensors/enabled">
    <!-- roll rate -->
    <sensor name="sensors/p/unit-noise">
      <input>sensors/zero</input>
      <noise variation="ABSOLUTE" distribution="GAUSSIAN"> 1.0 </noise>
    </sensor>
    <pure_gain name="sensors/p/noise-rad_sec">
      <input>sensors/p/unit-noise</input>
      <gain>sensors/p/noise-std-rad_sec</gain>
    </pure_gain>
    <summer name="sensors/p-rad_sec">
      <input>velocities/p-rad_sec</input>
      <input>sensors/p/noise-rad_sec</input>
      <input>sensors/p/bias-rad_sec</input>
    </summer>
    <!-- pitch rate -->
    <sensor name="sensors/q/unit-noise">
      <input>sensors/zero</input>
      <noise variation="ABSOLUTE" distribution="GAUSSIAN"> 1.0 </noise>
    </sensor>
    <pure_gain name="sensors/q/noise-rad_sec">
      <input>sensors/q/unit-noise</input>
      <gain>sensors/q/noise-std-rad_sec</gain>
    </pure_gain>
    <summer name="sensors/q-rad_sec">
      <input>velocities/q-rad_sec</input>
      <input>sensors/q/noise-rad_sec</input>
      <input>sensors/q/bias-rad_sec</input>
    </summer>
    <!-- yaw rate -->
    <sensor name="sensors/r/unit-noise">
      <input>sensors/zero</input>
      <noise variation="ABSOLUTE" distribution="GAUSSIAN"> 1.0 </noise>
    </sensor>
    <pure_gain name="sensors/r/noise-rad_sec">
      <input>sensors/r/unit-noise</input>
      <gain>sensors/r/noise-std-rad_sec</gain>
    </pure_gain>
    <summer name="sensors/r-rad_sec">
      <input>velocities/r-rad_sec</input>
      <input>sensors/r/noise-rad_sec</input>
      <input>sensors/r/bias-rad_sec</input>
    </summer>
    <!-- angle of attack -->
    <sensor name="sensors/alpha/unit-noise">
      <input>sensors/zero</input>
      <noise variation="ABSOLUTE" distribution="GAUSSIAN"> 1.0 </noise>
    </sensor>
    <pure_gain name="sensors/alpha/noise-rad">
      <input>sensors/alpha/unit-noise</input>
      <gain>sensors/alpha/noise-std-rad</gain>
    </pure_gain>
    <summer name="sensors/alpha-rad">
      <input>aero/alpha-rad</input>
      <input>sensors/alpha/noise-rad</input>
      <input>sensors/alpha/bias-rad</input>
    </summer>
    <!-- sideslip -->
    <sensor name="sensors/beta/unit-noise">
      <input>sensors/zero</input>
      <noise variation="ABSOLUTE" distribution="GAUSSIAN"> 1.0 </noise>
    </sensor>
    <pure_gain name="sensors/beta/noise-rad">
      <input>sensors/beta/unit-noise</input>
      <gain>sensors/beta/noise-std-rad</gain>
    </pure_gain>
    <summer name="sensors/beta-rad">
      <input>aero/beta-rad</input>
      <input>sensors/beta/noise-rad</input>
      <input>sensors/beta/bias-rad</input>
    </summer>
    <!-- bank -->
    <sensor name="sensors/phi/unit-noise">
      <input>sensors/zero</input>
      <noise variation="ABSOLUTE" distribution="GAUSSIAN"> 1.0 </noise>
    </sensor>
    <pure_gain name="sensors/phi/noise-rad">
      <input>sensors/phi/unit-noise</input>
      <gain>sensors/phi/noise-std-rad</gain>
    </pure_gain>
    <summer name="sensors/phi-rad">
      <input>attitude/phi-rad</input>
      <input>sensors/phi/noise-rad</input>
      <input>sensors/phi/bias-rad</input>
    </summer>
  </channel>
</system>
