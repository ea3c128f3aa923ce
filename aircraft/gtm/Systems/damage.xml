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
  Outputs  the point-mass weights and locations that carry the mass, CG and inertia change
           (channel "Mass", written by tools/gtm_mass_cases.py; README.md gives the model).
  The aerodynamic increments, rate-damping factors and rate-derivative increments are in
  gtm.xml, each times the armed case's state.

  Everything this system computes is a function of three things alone: whether the simulation
  time has reached the trigger, the case and the severity. So the channels that compute it run
  only in a step where one of the three differs from what they last ran with (damage/update,
  channel "Arming"), and hold their outputs in between, as they would have computed them again.
  The last values they ran with are damage/applied/*; before the first run they are -1, which
  none of the three can be, so the first step of the FCS (the initial conditions or the trim)
  runs them.
-->
<system name="damage">
  <property value="1.0e9">damage/trigger-time-s</property>
  <property value="1.0">damage/severity-cmd</property>
  <property value="4">damage/case-cmd</property>
  <property value="-1">damage/applied/triggered</property>
  <property value="-1">damage/applied/case-cmd</property>
  <property value="-1">damage/applied/severity-cmd</property>

  <channel name="Arming">
    <!-- 1 when the time has reached the trigger, the case or the severity differs from what the
         damage channels last ran with: they run in this step -->
    <fcs_function name="damage/update">
      <function>
        <or>
          <nq>
            <ge>
              <property>simulation/sim-time-sec</property>
              <property>damage/trigger-time-s</property>
            </ge>
            <property>damage/applied/triggered</property>
          </nq>
          <nq>
            <property>damage/case-cmd</property>
            <property>damage/applied/case-cmd</property>
          </nq>
          <nq>
            <property>damage/severity-cmd</property>
            <property>damage/applied/severity-cmd</property>
          </nq>
        </or>
      </function>
    </fcs_function>
  </channel>

  <channel name="Damage cases" execute="damage/update">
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

  <channel name="Lost surfaces" execute="damage/update">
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

  <!-- generated by tools/gtm_mass_cases.py: begin mass channel (do not edit) -->
  <channel name="Mass" execute="damage/update">
    <!-- Run only when the arming changes (damage/update): the weights and locations written are those of the last run until then -->
    <!-- Each lost part: three point masses keeping (1 - loss) of their weight -->
    <fcs_function name="damage/mass/rudder-weight-lbs">
      <function>
        <ifthen>
          <gt><property>damage/state</property><value>0</value></gt>
          <product>
            <value>163.96666667</value>
            <difference>
              <value>1.0</value>
              <sum>
                <property>damage/rudder-loss</property>
                <property>damage/vertical-tail-loss</property>
              </sum>
            </difference>
          </product>
          <value>163.96666667</value>
        </ifthen>
      </function>
      <output>inertia/pointmass-weight-lbs[2]</output>
      <output>inertia/pointmass-weight-lbs[3]</output>
      <output>inertia/pointmass-weight-lbs[4]</output>
    </fcs_function>
    <fcs_function name="damage/mass/fin-weight-lbs">
      <function>
        <ifthen>
          <gt><property>damage/state</property><value>0</value></gt>
          <product>
            <value>1488.20000000</value>
            <difference>
              <value>1.0</value>
              <property>damage/vertical-tail-loss</property>
            </difference>
          </product>
          <value>1488.20000000</value>
        </ifthen>
      </function>
      <output>inertia/pointmass-weight-lbs[5]</output>
      <output>inertia/pointmass-weight-lbs[6]</output>
      <output>inertia/pointmass-weight-lbs[7]</output>
    </fcs_function>
    <fcs_function name="damage/mass/left-outboard-flap-weight-lbs">
      <function>
        <ifthen>
          <gt><property>damage/state</property><value>0</value></gt>
          <product>
            <value>113.50000000</value>
            <difference>
              <value>1.0</value>
              <property>damage/left-outboard-flap-loss</property>
            </difference>
          </product>
          <value>113.50000000</value>
        </ifthen>
      </function>
      <output>inertia/pointmass-weight-lbs[8]</output>
      <output>inertia/pointmass-weight-lbs[9]</output>
      <output>inertia/pointmass-weight-lbs[10]</output>
    </fcs_function>
    <fcs_function name="damage/mass/left-wing-tip-weight-lbs">
      <function>
        <ifthen>
          <gt><property>damage/state</property><value>0</value></gt>
          <product>
            <value>1021.56666667</value>
            <difference>
              <value>1.0</value>
              <property>damage/left-wingtip-loss</property>
            </difference>
          </product>
          <value>1021.56666667</value>
        </ifthen>
      </function>
      <output>inertia/pointmass-weight-lbs[11]</output>
      <output>inertia/pointmass-weight-lbs[12]</output>
      <output>inertia/pointmass-weight-lbs[13]</output>
    </fcs_function>
    <fcs_function name="damage/mass/left-elevator-weight-lbs">
      <function>
        <ifthen>
          <gt><property>damage/state</property><value>0</value></gt>
          <product>
            <value>88.30000000</value>
            <difference>
              <value>1.0</value>
              <sum>
                <property>damage/left-elevator-loss</property>
                <property>damage/left-stabilizer-loss</property>
              </sum>
            </difference>
          </product>
          <value>88.30000000</value>
        </ifthen>
      </function>
      <output>inertia/pointmass-weight-lbs[14]</output>
      <output>inertia/pointmass-weight-lbs[15]</output>
      <output>inertia/pointmass-weight-lbs[16]</output>
    </fcs_function>
    <fcs_function name="damage/mass/left-stabilizer-weight-lbs">
      <function>
        <ifthen>
          <gt><property>damage/state</property><value>0</value></gt>
          <product>
            <value>655.80000000</value>
            <difference>
              <value>1.0</value>
              <property>damage/left-stabilizer-loss</property>
            </difference>
          </product>
          <value>655.80000000</value>
        </ifthen>
      </function>
      <output>inertia/pointmass-weight-lbs[17]</output>
      <output>inertia/pointmass-weight-lbs[18]</output>
      <output>inertia/pointmass-weight-lbs[19]</output>
    </fcs_function>
    <!-- The wing fuel (both point masses) shifts by damage/state x the armed case's shift (in, by case number) -->
    <fcs_function name="damage/mass/wing-fuel-x-in">
      <function>
        <ifthen>
          <gt><property>damage/state</property><value>0</value></gt>
          <sum>
            <value>1093.99000000</value>
            <product>
              <property>damage/state</property>
              <table>
                <independentVar lookup="row">damage/case-cmd</independentVar>
                <tableData>
                  1      -2.47749535
                  2     -21.33719225
                  3      -0.20714106
                  4      -2.69849617
                  5      -0.99632643
                  6     -10.27533862
                </tableData>
              </table>
            </product>
          </sum>
          <value>1093.99000000</value>
        </ifthen>
      </function>
      <output>inertia/pointmass-location-X-inches[0]</output>
      <output>inertia/pointmass-location-X-inches[1]</output>
    </fcs_function>
    <fcs_function name="damage/mass/left-wing-fuel-y-in">
      <function>
        <ifthen>
          <gt><property>damage/state</property><value>0</value></gt>
          <sum>
            <value>-240.00000000</value>
            <product>
              <property>damage/state</property>
              <table>
                <independentVar lookup="row">damage/case-cmd</independentVar>
                <tableData>
                  1       0.00717185
                  2       0.05767990
                  3       0.73568642
                  4      11.32917242
                  5       0.16129891
                  6       1.50478919
                </tableData>
              </table>
            </product>
          </sum>
          <value>-240.00000000</value>
        </ifthen>
      </function>
      <output>inertia/pointmass-location-Y-inches[0]</output>
    </fcs_function>
    <fcs_function name="damage/mass/right-wing-fuel-y-in">
      <function>
        <ifthen>
          <gt><property>damage/state</property><value>0</value></gt>
          <sum>
            <value>240.00000000</value>
            <product>
              <property>damage/state</property>
              <table>
                <independentVar lookup="row">damage/case-cmd</independentVar>
                <tableData>
                  1       0.00717185
                  2       0.05767990
                  3       0.73568642
                  4      11.32917242
                  5       0.16129891
                  6       1.50478919
                </tableData>
              </table>
            </product>
          </sum>
          <value>240.00000000</value>
        </ifthen>
      </function>
      <output>inertia/pointmass-location-Y-inches[1]</output>
    </fcs_function>
    <fcs_function name="damage/mass/wing-fuel-z-in">
      <function>
        <ifthen>
          <gt><property>damage/state</property><value>0</value></gt>
          <sum>
            <value>0.00000000</value>
            <product>
              <property>damage/state</property>
              <table>
                <independentVar lookup="row">damage/case-cmd</independentVar>
                <tableData>
                  1      -0.54897623
                  2      -4.25838400
                  3      -0.02008260
                  4      -0.47993392
                  5      -0.08735330
                  6      -0.61460895
                </tableData>
              </table>
            </product>
          </sum>
          <value>0.00000000</value>
        </ifthen>
      </function>
      <output>inertia/pointmass-location-Z-inches[0]</output>
      <output>inertia/pointmass-location-Z-inches[1]</output>
    </fcs_function>
  </channel>
  <!-- generated by tools/gtm_mass_cases.py: end mass channel -->

  <channel name="Applied" execute="damage/update">
    <!-- What the damage channels ran with in this step (the last channel to run) -->
    <fcs_function name="damage/applied/triggered-now">
      <function>
        <ge>
          <property>simulation/sim-time-sec</property>
          <property>damage/trigger-time-s</property>
        </ge>
      </function>
      <output>damage/applied/triggered</output>
    </fcs_function>
    <pure_gain name="damage/applied/case-cmd-now">
      <input>damage/case-cmd</input>
      <gain>1.0</gain>
      <output>damage/applied/case-cmd</output>
    </pure_gain>
    <pure_gain name="damage/applied/severity-cmd-now">
      <input>damage/severity-cmd</input>
      <gain>1.0</gain>
      <output>damage/applied/severity-cmd</output>
    </pure_gain>
  </channel>
</system>
