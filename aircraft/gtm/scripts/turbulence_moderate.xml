<?xml version="1.0"?>
<!--
  The scenario turbulence_moderate.toml in plain JSBSim, with every control held at its trim value
  (the flight-control computer is not in it): 25 % left wing-tip loss at 2 s, pitch doublet,
  moderate Dryden turbulence, GTM T2 instruments, gamma tuned for a 45 deg phase margin. Run it with
  the jsbsim command of the jsbsim Python package, its root option set to the folder holding
  aircraft/gtm (aircraft/gtm/README.md). It writes turbulence_moderate.csv (the state, the
  disturbance and the instruments' measurements at 60 Hz) in the output folder. Written by
  tools/scenario_script.py from scenarios/turbulence_moderate.toml (do not edit).
-->
<runscript name="GTM-like twin-jet, turbulence_moderate, controls held">
  <use aircraft="gtm" initialize="damage_case_init"/>

  <run start="0.0" end="40.0" dt="0.0083333333">
    <event name="Aircraft, instruments, damage and trim">
      <condition> simulation/sim-time-sec ge 0.0 </condition>
      <set name="fcs/actuator-bandwidth-rad_s" value="100.0"/>
      <set name="fcs/aileron-rate-limit-rad_s" value="174.53292519943295"/>
      <set name="fcs/spoiler-rate-limit-rad_s" value="174.53292519943295"/>
      <set name="fcs/elevator-rate-limit-rad_s" value="174.53292519943295"/>
      <set name="fcs/rudder-rate-limit-rad_s" value="174.53292519943295"/>
      <set name="sensors/enabled" value="1.0"/>
      <set name="sensors/p/noise-std-rad_sec" value="0.009337511498169663"/>
      <set name="sensors/p/bias-rad_sec" value="-9.948376736367679e-05"/>
      <set name="sensors/p/unit-noise/randomseed" value="1835504127.0"/>
      <set name="sensors/q/noise-std-rad_sec" value="0.00826762466669714"/>
      <set name="sensors/q/bias-rad_sec" value="-0.0002007128639793479"/>
      <set name="sensors/q/unit-noise/randomseed" value="1731038949.0"/>
      <set name="sensors/r/noise-std-rad_sec" value="0.005928883469024738"/>
      <set name="sensors/r/bias-rad_sec" value="-0.0004991641660703782"/>
      <set name="sensors/r/unit-noise/randomseed" value="1320224556.0"/>
      <set name="sensors/alpha/noise-std-rad" value="0.0005410520681182421"/>
      <set name="sensors/alpha/bias-rad" value="0.0"/>
      <set name="sensors/alpha/unit-noise/randomseed" value="182557857.0"/>
      <set name="sensors/beta/noise-std-rad" value="0.0005759586531581288"/>
      <set name="sensors/beta/bias-rad" value="0.0"/>
      <set name="sensors/beta/unit-noise/randomseed" value="321059914.0"/>
      <set name="sensors/phi/noise-std-rad" value="0.00034906585039886593"/>
      <set name="sensors/phi/bias-rad" value="0.0"/>
      <set name="sensors/phi/unit-noise/randomseed" value="1226144109.0"/>
      <set name="damage/case-cmd" value="4.0"/>
      <set name="damage/trigger-time-s" value="2.0"/>
      <set name="damage/severity-cmd" value="1.0"/>
      <set name="ic/h-sl-ft" value="15000.0"/>
      <set name="ic/mach" value="0.6"/>
      <set name="ic/gamma-deg" value="0.0"/>
      <set name="simulation/do_simple_trim" value="1"/>
      <notify>
        <property>aero/alpha-deg</property>
        <property>fcs/throttle-cmd-norm[0]</property>
        <property>fcs/stabilizer-pos-rad</property>
      </notify>
    </event>
    <event name="Turbulence, after the trim">
      <condition> simulation/sim-time-sec ge 0.0 </condition>
      <set name="atmosphere/randomseed" value="1.0"/>
      <set name="atmosphere/turb-type" value="3.0"/>
      <set name="atmosphere/turbulence/milspec/severity" value="4.0"/>
      <set name="atmosphere/turbulence/milspec/windspeed_at_20ft_AGL-fps" value="50.63429571303587"/>
    </event>
    <event name="Damage">
      <condition> damage/left-wingtip-loss gt 0.0 </condition>
      <notify>
        <property>velocities/p-rad_sec</property>
      </notify>
    </event>
  </run>

  <output name="turbulence_moderate.csv" type="CSV" rate="60">
    <property>damage/state</property>
    <property>velocities/p-rad_sec</property>
    <property>velocities/q-rad_sec</property>
    <property>velocities/r-rad_sec</property>
    <property>aero/alpha-rad</property>
    <property>aero/beta-rad</property>
    <property>attitude/phi-rad</property>
    <property>attitude/theta-rad</property>
    <property>attitude/psi-rad</property>
    <property>position/h-sl-ft</property>
    <property>velocities/vt-fps</property>
    <property>sensors/p-rad_sec</property>
    <property>sensors/q-rad_sec</property>
    <property>sensors/r-rad_sec</property>
    <property>sensors/alpha-rad</property>
    <property>sensors/beta-rad</property>
    <property>sensors/phi-rad</property>
    <property>atmosphere/wind-north-fps</property>
    <property>atmosphere/wind-east-fps</property>
    <property>atmosphere/total-wind-north-fps</property>
    <property>atmosphere/total-wind-east-fps</property>
    <property>atmosphere/total-wind-down-fps</property>
    <property>atmosphere/turb-north-fps</property>
    <property>atmosphere/turb-east-fps</property>
    <property>atmosphere/turb-down-fps</property>
    <property>atmosphere/p-turb-rad_sec</property>
    <property>atmosphere/q-turb-rad_sec</property>
    <property>atmosphere/r-turb-rad_sec</property>
    <property>fcs/left-aileron-pos-rad</property>
    <property>fcs/elevator-pos-rad</property>
    <property>fcs/rudder-pos-rad</property>
  </output>
</runscript>
