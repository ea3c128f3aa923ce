<?xml version="1.0"?>
<!--
  The 25 % left wing-tip loss of the GTM-like twin-jet, inside the aircraft.

  Inputs   damage/trigger-time-s   simulation time of the loss, s (default 1e9: never)
           damage/severity-cmd     size of the loss, 0..1 (default 1: the 25 % case)
  State    damage/left-wingtip-loss            0 before the trigger, the severity from then on
           damage/left-aileron-effectiveness   1 - loss (the aerodynamics multiply every effect
                                               of the left aileron by it)
  Outputs  the point-mass weights that carry the mass-property change (see README.md):
           [0] left outboard wing 3065 lb * (1 - loss)
           [2] left wing fuel 15000 lb - 703.35 lb * loss, [3] right wing fuel 15000 lb + 703.35 lb * loss
  The aerodynamic increments (dmg_* of the figures) are in gtm.xml, scaled by the loss.
-->
<system name="damage">
  <property value="1.0e9">damage/trigger-time-s</property>
  <property value="1.0">damage/severity-cmd</property>
  <property value="3065.0">damage/outboard-wing-weight-lbs</property>
  <property value="15000.0">damage/wing-fuel-weight-lbs</property>
  <property value="703.35">damage/fuel-shift-lbs</property>

  <channel name="Wing-tip loss">
    <pure_gain name="damage/severity">
      <input>damage/severity-cmd</input>
      <gain>1.0</gain>
      <clipto>
        <min>0.0</min>
        <max>1.0</max>
      </clipto>
    </pure_gain>
    <switch name="damage/left-wingtip-loss">
      <default value="0.0"/>
      <test logic="AND" value="damage/severity">
        simulation/sim-time-sec GE damage/trigger-time-s
      </test>
    </switch>
    <fcs_function name="damage/left-aileron-effectiveness">
      <function>
        <difference>
          <value>1.0</value>
          <property>damage/left-wingtip-loss</property>
        </difference>
      </function>
    </fcs_function>
    <fcs_function name="damage/left-outboard-wing-weight">
      <function>
        <product>
          <property>damage/outboard-wing-weight-lbs</property>
          <difference>
            <value>1.0</value>
            <property>damage/left-wingtip-loss</property>
          </difference>
        </product>
      </function>
      <output>inertia/pointmass-weight-lbs[0]</output>
    </fcs_function>
    <fcs_function name="damage/left-wing-fuel-weight">
      <function>
        <difference>
          <property>damage/wing-fuel-weight-lbs</property>
          <product>
            <property>damage/fuel-shift-lbs</property>
            <property>damage/left-wingtip-loss</property>
          </product>
        </difference>
      </function>
      <output>inertia/pointmass-weight-lbs[2]</output>
    </fcs_function>
    <fcs_function name="damage/right-wing-fuel-weight">
      <function>
        <sum>
          <property>damage/wing-fuel-weight-lbs</property>
          <product>
            <property>damage/fuel-shift-lbs</property>
            <property>damage/left-wingtip-loss</property>
          </product>
        </sum>
      </function>
      <output>inertia/pointmass-weight-lbs[3]</output>
    </fcs_function>
  </channel>
</system>
