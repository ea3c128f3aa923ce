<?xml version="1.0"?>
<!--
  Damage case 3 (left_outboard_flap) in plain JSBSim: left outboard flap lost. The GTM-like
  twin-jet, trimmed at 15,000 ft, Mach 0.6, is damaged at t = 2 s with every control held at its
  trim value. Run it with the jsbsim command of the jsbsim Python package, its root option set to
  the folder holding aircraft/gtm (the command line and what the flight shows are in
  aircraft/gtm/README.md). It writes damage_case_left_outboard_flap.csv (the state, the damage and
  the mass properties at 60 Hz) in the output folder. Written by tools/gtm_damage_cases.py from
  gtm_adaptive.plant.damage.CASES (do not edit).
-->
<runscript name="GTM-like twin-jet, damage case 3 (left outboard flap lost), controls held">
  <use aircraft="gtm" initialize="damage_case_init"/>

  <run start="0.0" end="20.0" dt="0.0083333333">
    <event name="Trim at the design point">
      <condition> simulation/sim-time-sec ge 0.0 </condition>
      <set name="damage/case-cmd" value="3"/>
      <set name="damage/trigger-time-s" value="2.0"/>
      <set name="damage/severity-cmd" value="1.0"/>
      <set name="simulation/do_simple_trim" value="1"/>
      <notify>
        <property>aero/alpha-deg</property>
        <property>fcs/throttle-cmd-norm[0]</property>
        <property>fcs/stabilizer-pos-rad</property>
      </notify>
    </event>
    <event name="Damage">
      <condition> damage/left-outboard-flap-loss gt 0.0 </condition>
      <notify>
        <property>inertia/weight-lbs</property>
        <property>inertia/cg-x-in</property>
        <property>inertia/cg-y-in</property>
      </notify>
    </event>
    <event name="Two seconds later">
      <condition> simulation/sim-time-sec ge 4.0 </condition>
      <notify>
        <property>velocities/p-rad_sec</property>
        <property>velocities/q-rad_sec</property>
        <property>velocities/r-rad_sec</property>
        <property>attitude/phi-deg</property>
        <property>aero/beta-deg</property>
      </notify>
    </event>
  </run>

  <output name="damage_case_left_outboard_flap.csv" type="CSV" rate="60">
    <property>damage/case-cmd</property>
    <property>damage/state</property>
    <property>damage/left-outboard-flap-loss</property>
    <property>velocities/p-rad_sec</property>
    <property>velocities/q-rad_sec</property>
    <property>velocities/r-rad_sec</property>
    <property>attitude/phi-rad</property>
    <property>attitude/theta-rad</property>
    <property>attitude/psi-rad</property>
    <property>aero/alpha-rad</property>
    <property>aero/beta-rad</property>
    <property>position/h-sl-ft</property>
    <property>velocities/vc-kts</property>
    <property>inertia/weight-lbs</property>
    <property>inertia/cg-x-in</property>
    <property>inertia/cg-y-in</property>
    <property>inertia/cg-z-in</property>
    <property>inertia/ixx-slugs_ft2</property>
    <property>inertia/iyy-slugs_ft2</property>
    <property>inertia/izz-slugs_ft2</property>
    <property>fcs/left-aileron-pos-rad</property>
    <property>fcs/right-aileron-pos-rad</property>
    <property>fcs/left-elevator-pos-rad</property>
    <property>fcs/right-elevator-pos-rad</property>
    <property>fcs/elevator-pos-rad</property>
    <property>fcs/stabilizer-pos-rad</property>
    <property>fcs/rudder-pos-rad</property>
    <property>fcs/throttle-cmd-norm[0]</property>
  </output>
</runscript>
