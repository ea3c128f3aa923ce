<?xml version="1.0"?>
<!--
  The damage case in plain JSBSim: the GTM-like twin-jet trimmed at 15,000 ft, Mach 0.6, loses
  25 % of its left wing at t = 2 s with every control held at its trim value, and rolls off to
  the left. Run it with the jsbsim command of the jsbsim Python package, its root option set to
  the folder holding aircraft/gtm (the command line is in aircraft/gtm/README.md). It writes
  damage_case.csv (20 properties at 60 Hz) in the working directory.
-->
<runscript name="GTM-like twin-jet, 25 % left wing-tip loss at t = 2 s, controls held">
  <use aircraft="gtm" initialize="damage_case_init"/>

  <run start="0.0" end="8.0" dt="0.0083333333">
    <event name="Trim at the design point">
      <condition> simulation/sim-time-sec ge 0.0 </condition>
      <set name="simulation/do_simple_trim" value="1"/>
      <set name="damage/trigger-time-s" value="2.0"/>
      <set name="damage/severity-cmd" value="1.0"/>
      <notify>
        <property>aero/alpha-deg</property>
        <property>fcs/throttle-cmd-norm[0]</property>
        <property>fcs/stabilizer-pos-rad</property>
      </notify>
    </event>
    <event name="Left wing tip lost">
      <condition> damage/left-wingtip-loss gt 0.0 </condition>
      <notify>
        <property>inertia/weight-lbs</property>
        <property>inertia/cg-y-in</property>
        <property>velocities/p-rad_sec</property>
      </notify>
    </event>
    <event name="One second later">
      <condition> simulation/sim-time-sec ge 3.0 </condition>
      <notify>
        <property>velocities/p-rad_sec</property>
        <property>attitude/phi-deg</property>
      </notify>
    </event>
  </run>

  <output name="damage_case.csv" type="CSV" rate="60">
    <property>damage/left-wingtip-loss</property>
    <property>velocities/p-rad_sec</property>
    <property>velocities/q-rad_sec</property>
    <property>velocities/r-rad_sec</property>
    <property>attitude/phi-rad</property>
    <property>attitude/theta-rad</property>
    <property>aero/alpha-rad</property>
    <property>aero/beta-rad</property>
    <property>position/h-sl-ft</property>
    <property>velocities/vc-kts</property>
    <property>inertia/weight-lbs</property>
    <property>inertia/cg-x-in</property>
    <property>inertia/cg-y-in</property>
    <property>inertia/ixx-slugs_ft2</property>
    <property>fcs/left-aileron-pos-rad</property>
    <property>fcs/right-aileron-pos-rad</property>
    <property>fcs/elevator-pos-rad</property>
    <property>fcs/stabilizer-pos-rad</property>
    <property>fcs/rudder-pos-rad</property>
    <property>fcs/throttle-cmd-norm[0]</property>
  </output>
</runscript>
