<?xml version="1.0"?>
<!--
  The six damage cases of NASA's GTM simulation, inside the GTM-like twin-jet.

  Inputs   damage/case-cmd         which case, numbered as the release numbers them: 1 rudder,
                                   2 vertical tail, 3 left outboard flap, 4 left wing tip (25 %),
                                   5 left elevator, 6 left stabilizer (with its elevator);
                                   0 or any other value: none. Default 4.
           damage/severity-cmd     size of the damage, 0..1, scaling every increment (default 1)
           damage/trigger-time-s   simulation time of the damage, s (default 1e9: never)
  State    one property per case, 0 before the trigger (and for the other cases), the severity
           from then on: damage/rudder-loss, damage/vertical-tail-loss,
           damage/left-outboard-flap-loss, damage/left-wingtip-loss, damage/left-elevator-loss,
           damage/left-stabilizer-loss; damage/state is the one of the armed case.
           damage/*-effectiveness  1 - the loss of a surface (the aerodynamics multiply every
                                   effect of its deflection by it): rudder (cases 1, 2), left
                                   aileron (4), left elevator (5, 6), left stabilizer (6)
  Outputs  the point-mass weights that carry the mass change of case 4 (channel "Mass"):
           [0] left outboard wing 3065 lb * (1 - loss), [2] left wing fuel 15000 lb - 703.35 lb
           * loss, [3] right wing fuel 15000 lb + 703.35 lb * loss
  The aerodynamic increments, rate-damping factors and rate-derivative increments are in
  gtm.xml, each times its case's state.
-->
<system name="damage">
  <property value="1.0e9">damage/trigger-time-s</property>
  <property value="1.0">damage/severity-cmd</property>
  <property value="4">damage/case-cmd</property>
  <property value="3065.0">damage/outboard-wing-weight-lbs</property>
  <property value="15000.0">damage/wing-fuel-weight-lbs</property>
  <property value="703.35">damage/fuel-shift-lbs</property>

  <channel name="Damage cases">
    <pure_gain name="damage/severity">
      <input>damage/severity-cmd</input>
      <gain>1.0</gain>
      <clipto>
        <min>0.0</min>
        <max>1.0</max>
      </clipto>
    </pure_gain>
    <switch name="damage/rudder-loss">
      <default value="0.0"/>
      <test logic="AND" value="damage/severity">
        simulation/sim-time-sec GE damage/trigger-time-s
        damage/case-cmd EQ 1
      </test>
    </switch>
    <switch name="damage/vertical-tail-loss">
      <default value="0.0"/>
      <test logic="AND" value="damage/severity">
        simulation/sim-time-sec GE damage/trigger-time-s
        damage/case-cmd EQ 2
      </test>
    </switch>
    <switch name="damage/left-outboard-flap-loss">
      <default value="0.0"/>
      <test logic="AND" value="damage/severity">
        simulation/sim-time-sec GE damage/trigger-time-s
        damage/case-cmd EQ 3
      </test>
    </switch>
    <switch name="damage/left-wingtip-loss">
      <default value="0.0"/>
      <test logic="AND" value="damage/severity">
        simulation/sim-time-sec GE damage/trigger-time-s
        damage/case-cmd EQ 4
      </test>
    </switch>
    <switch name="damage/left-elevator-loss">
      <default value="0.0"/>
      <test logic="AND" value="damage/severity">
        simulation/sim-time-sec GE damage/trigger-time-s
        damage/case-cmd EQ 5
      </test>
    </switch>
    <switch name="damage/left-stabilizer-loss">
      <default value="0.0"/>
      <test logic="AND" value="damage/severity">
        simulation/sim-time-sec GE damage/trigger-time-s
        damage/case-cmd EQ 6
      </test>
    </switch>
    <summer name="damage/state">
      <input>damage/rudder-loss</input>
      <input>damage/vertical-tail-loss</input>
      <input>damage/left-outboard-flap-loss</input>
      <input>damage/left-wingtip-loss</input>
      <input>damage/left-elevator-loss</input>
      <input>damage/left-stabilizer-loss</input>
    </summer>
  </channel>

  <channel name="Lost surfaces">
    <fcs_function name="damage/rudder-effectiveness">
      <function>
        <difference>
          <value>1.0</value>
          <sum>
            <property>damage/rudder-loss</property>
            <property>damage/vertical-tail-loss</property>
          </sum>
        </difference>
      </function>
    </fcs_function>
    <fcs_function name="damage/left-aileron-effectiveness">
      <function>
        <difference>
          <value>1.0</value>
          <property>damage/left-wingtip-loss</property>
        </difference>
      </function>
    </fcs_function>
    <fcs_function name="damage/left-elevator-effectiveness">
      <function>
        <difference>
          <value>1.0</value>
          <sum>
            <property>damage/left-elevator-loss</property>
            <property>damage/left-stabilizer-loss</property>
          </sum>
        </difference>
      </function>
    </fcs_function>
    <fcs_function name="damage/left-stabilizer-effectiveness">
      <function>
        <difference>
          <value>1.0</value>
          <property>damage/left-stabilizer-loss</property>
        </difference>
      </function>
    </fcs_function>
  </channel>

  <!-- The wing-tip loss (case 4): the outboard-wing point mass dropped and wing fuel moved from
       the left to the right wing point mass (README.md). -->
  <channel name="Mass">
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
