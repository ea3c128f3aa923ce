<?xml version="1.0"?>
<!--
  GTM-like twin-jet transport, full scale (a dynamic scale-up of NASA's 5.5 % GTM T2), with a
  scripted loss of the outboard 25 % of the left wing. Sources of every number, conventions and
  the damage model: README.md next to this file.

  Structural frame (JSBSim): x aft from the nose, y right, z up, inches.
  Nominal CG 21.99 % MAC = x 1093.99 in; aerodynamic reference (AERORP) 25 % MAC = x 1100 in.
-->
<fdm_config name="gtm" version="2.0" release="ALPHA">

  <fileheader>
    <author>gtm-adaptive</author>
    <filecreationdate>2026-12-12</filecreationdate>
    <version>1.0</version>
    <description>GTM-like twin-jet transport with a 25 % left wing-tip loss (damage/left-wingtip-loss)</description>
  </fileheader>

  <metrics>
    <wingarea unit="FT2"> 1951.0 </wingarea>
    <wingspan unit="FT"> 124.5 </wingspan>
    <chord unit="FT"> 16.64 </chord>
    <location name="AERORP" unit="IN">
      <x> 1100.0 </x>
      <y> 0.0 </y>
      <z> 0.0 </z>
    </location>
    <location name="EYEPOINT" unit="IN">
      <x> 120.0 </x>
      <y> -20.0 </y>
      <z> 40.0 </z>
    </location>
    <location name="VRP" unit="IN">
      <x> 1093.99 </x>
      <y> 0.0 </y>
      <z> 0.0 </z>
    </location>
  </metrics>

  <!--
    Totals of the nominal aircraft (base + point masses + tank): 218,500 lb, CG (1093.99, 0, 0) in,
    Ixx 1.527e6, Iyy 5.822e6, Izz 6.988e6, Ixz 0.343e6 slug ft2 (body axes, Ixz = integral of x z dm).
    The base values below are those totals minus the point masses and the tank (parallel axis
    theorem); README.md gives the derivation. JSBSim's default convention applies to the products:
    the file holds the negated structural-frame products.
  -->
  <mass_balance>
    <ixx unit="SLUG*FT2"> 520074.8 </ixx>
    <iyy unit="SLUG*FT2"> 5777891.2 </iyy>
    <izz unit="SLUG*FT2"> 5940845.9 </izz>
    <ixy unit="SLUG*FT2"> 0.0 </ixy>
    <ixz unit="SLUG*FT2"> -333955.3 </ixz>
    <iyz unit="SLUG*FT2"> 0.0 </iyz>
    <emptywt unit="LBS"> 172370.0 </emptywt>
    <location name="CG" unit="IN">
      <x> 1087.7511 </x>
      <y> 0.0 </y>
      <z> -1.3382 </z>
    </location>
    <!-- [0] left outboard wing (the part that is lost): dropped by damage/left-wingtip-loss -->
    <pointmass name="left-outboard-wing">
      <weight unit="LBS"> 3065.0 </weight>
      <location unit="IN">
        <x> 1269.423 </x>
        <y> -691.142 </y>
        <z> 37.628 </z>
      </location>
    </pointmass>
    <!-- [1] right outboard wing, the mirror image of [0] -->
    <pointmass name="right-outboard-wing">
      <weight unit="LBS"> 3065.0 </weight>
      <location unit="IN">
        <x> 1269.423 </x>
        <y> 691.142 </y>
        <z> 37.628 </z>
      </location>
    </pointmass>
    <!-- [2], [3] wing fuel; the damage moves 703.35 lb from [2] to [3] (lateral CG shift) -->
    <pointmass name="left-wing-fuel">
      <weight unit="LBS"> 15000.0 </weight>
      <location unit="IN">
        <x> 1093.99 </x>
        <y> -240.0 </y>
        <z> 0.0 </z>
      </location>
    </pointmass>
    <pointmass name="right-wing-fuel">
      <weight unit="LBS"> 15000.0 </weight>
      <location unit="IN">
        <x> 1093.99 </x>
        <y> 240.0 </y>
        <z> 0.0 </z>
      </location>
    </pointmass>
  </mass_balance>

  <!-- No landing gear: the model is for flight from an air start. Flights end at the scenario's
       minimum altitude; contact with the ground is not modelled. -->
  <ground_reactions/>

  <!-- Two turbofans at y = +-21.5 ft, 140 in below the CG (T2: +-14.20 in, 7.7 in below its datum,
       scaled by 1/0.055). One centre tank at the CG feeds both; fuel is frozen (see the FCS) so
       the mass properties change only with the damage. -->
  <propulsion>
    <engine file="gtm_turbofan">
      <feed>0</feed>
      <thruster file="direct">
        <location unit="IN">
          <x> 943.6 </x>
          <y> -258.2 </y>
          <z> -140.0 </z>
        </location>
        <orient unit="DEG">
          <roll> 0.0 </roll>
          <pitch> 0.0 </pitch>
          <yaw> 0.0 </yaw>
        </orient>
      </thruster>
    </engine>
    <engine file="gtm_turbofan">
      <feed>0</feed>
      <thruster file="direct">
        <location unit="IN">
          <x> 943.6 </x>
          <y> 258.2 </y>
          <z> -140.0 </z>
        </location>
        <orient unit="DEG">
          <roll> 0.0 </roll>
          <pitch> 0.0 </pitch>
          <yaw> 0.0 </yaw>
        </orient>
      </thruster>
    </engine>
    <tank type="FUEL">
      <location unit="IN">
        <x> 1093.99 </x>
        <y> 0.0 </y>
        <z> 0.0 </z>
      </location>
      <capacity unit="LBS"> 12000.0 </capacity>
      <contents unit="LBS"> 10000.0 </contents>
      <type>JET-A</type>
    </tank>
  </propulsion>

  <system file="damage"/>

  <!--
    Flight control system: commands (norm) -> mixing -> actuators (first-order lag, rate limit;
    positions limited by clipping the commands) -> surface positions (rad).
    Sign conventions of the positions: ailerons and elevator and stabilizer trailing edge down
    positive, spoilers up positive, rudder positive as the figures' rudder derivatives
    (CY > 0, Cn < 0). fcs/aileron-cmd-norm > 0 rolls right: left aileron down, right aileron up,
    right roll spoiler up.
  -->
  <flight_control name="gtm-fcs">
    <property value="0.3490659">fcs/aileron-cmd-max-rad</property>
    <property value="0.5235988">fcs/elevator-cmd-max-rad</property>
    <property value="0.5235988">fcs/rudder-cmd-max-rad</property>
    <property value="0.1745329">fcs/stabilizer-cmd-max-rad</property>
    <property value="0.6981317">fcs/roll-spoiler-max-rad</property>
    <property value="0.0">fcs/left-aileron-test-offset-rad</property>
    <!-- Actuator dynamics of the primary surfaces, as properties so that a scenario (or a JSBSim
         script) can change them: the first-order lag C of C/(s + C) and the rate limits. -->
    <property value="20.0">fcs/actuator-bandwidth-rad_s</property>
    <property value="0.9599">fcs/aileron-rate-limit-rad_s</property>
    <property value="1.0472">fcs/spoiler-rate-limit-rad_s</property>
    <property value="0.6981">fcs/elevator-rate-limit-rad_s</property>
    <property value="0.8727">fcs/rudder-rate-limit-rad_s</property>

    <channel name="Fuel">
      <fcs_function name="fcs/fuel-freeze">
        <function>
          <value>1</value>
        </function>
        <output>propulsion/fuel_freeze</output>
      </fcs_function>
    </channel>

    <channel name="Roll">
      <pure_gain name="fcs/roll-cmd-limited">
        <input>fcs/aileron-cmd-norm</input>
        <gain>1.0</gain>
        <clipto>
          <min>-1.0</min>
          <max>1.0</max>
        </clipto>
      </pure_gain>
      <pure_gain name="fcs/left-aileron-cmd-rad">
        <input>fcs/roll-cmd-limited</input>
        <gain>fcs/aileron-cmd-max-rad</gain>
      </pure_gain>
      <pure_gain name="fcs/right-aileron-cmd-rad">
        <input>-fcs/roll-cmd-limited</input>
        <gain>fcs/aileron-cmd-max-rad</gain>
      </pure_gain>
      <fcs_function name="fcs/right-spoiler-cmd-rad">
        <function>
          <product>
            <max>
              <value>0.0</value>
              <property>fcs/roll-cmd-limited</property>
            </max>
            <property>fcs/roll-spoiler-max-rad</property>
          </product>
        </function>
      </fcs_function>
      <fcs_function name="fcs/left-spoiler-cmd-rad">
        <function>
          <product>
            <max>
              <value>0.0</value>
              <product>
                <value>-1.0</value>
                <property>fcs/roll-cmd-limited</property>
              </product>
            </max>
            <property>fcs/roll-spoiler-max-rad</property>
          </product>
        </function>
      </fcs_function>
      <actuator name="fcs/left-aileron-actuator">
        <input>fcs/left-aileron-cmd-rad</input>
        <lag> fcs/actuator-bandwidth-rad_s </lag>
        <rate_limit> fcs/aileron-rate-limit-rad_s </rate_limit>
        <output>fcs/left-aileron-actuator-rad</output>
      </actuator>
      <summer name="fcs/left-aileron-sum">
        <input>fcs/left-aileron-actuator-rad</input>
        <input>fcs/left-aileron-test-offset-rad</input>
        <output>fcs/left-aileron-pos-rad</output>
      </summer>
      <actuator name="fcs/right-aileron-actuator">
        <input>fcs/right-aileron-cmd-rad</input>
        <lag> fcs/actuator-bandwidth-rad_s </lag>
        <rate_limit> fcs/aileron-rate-limit-rad_s </rate_limit>
        <output>fcs/right-aileron-pos-rad</output>
      </actuator>
      <actuator name="fcs/left-spoiler-actuator">
        <input>fcs/left-spoiler-cmd-rad</input>
        <lag> fcs/actuator-bandwidth-rad_s </lag>
        <rate_limit> fcs/spoiler-rate-limit-rad_s </rate_limit>
        <output>fcs/left-spoiler-pos-rad</output>
      </actuator>
      <actuator name="fcs/right-spoiler-actuator">
        <input>fcs/right-spoiler-cmd-rad</input>
        <lag> fcs/actuator-bandwidth-rad_s </lag>
        <rate_limit> fcs/spoiler-rate-limit-rad_s </rate_limit>
        <output>fcs/right-spoiler-pos-rad</output>
      </actuator>
    </channel>

    <channel name="Pitch">
      <pure_gain name="fcs/elevator-cmd-limited">
        <input>fcs/elevator-cmd-norm</input>
        <gain>1.0</gain>
        <clipto>
          <min>-1.0</min>
          <max>1.0</max>
        </clipto>
      </pure_gain>
      <pure_gain name="fcs/elevator-cmd-rad">
        <input>fcs/elevator-cmd-limited</input>
        <gain>fcs/elevator-cmd-max-rad</gain>
      </pure_gain>
      <actuator name="fcs/elevator-actuator">
        <input>fcs/elevator-cmd-rad</input>
        <lag> fcs/actuator-bandwidth-rad_s </lag>
        <rate_limit> fcs/elevator-rate-limit-rad_s </rate_limit>
        <output>fcs/elevator-pos-rad</output>
      </actuator>
      <pure_gain name="fcs/stabilizer-cmd-limited">
        <input>fcs/pitch-trim-cmd-norm</input>
        <gain>1.0</gain>
        <clipto>
          <min>-1.0</min>
          <max>1.0</max>
        </clipto>
      </pure_gain>
      <pure_gain name="fcs/stabilizer-cmd-rad">
        <input>fcs/stabilizer-cmd-limited</input>
        <gain>fcs/stabilizer-cmd-max-rad</gain>
      </pure_gain>
      <actuator name="fcs/stabilizer-actuator">
        <input>fcs/stabilizer-cmd-rad</input>
        <lag> 10.0 </lag>
        <rate_limit> 0.008727 </rate_limit>
        <output>fcs/stabilizer-pos-rad</output>
      </actuator>
    </channel>

    <channel name="Yaw">
      <pure_gain name="fcs/rudder-cmd-limited">
        <input>fcs/rudder-cmd-norm</input>
        <gain>1.0</gain>
        <clipto>
          <min>-1.0</min>
          <max>1.0</max>
        </clipto>
      </pure_gain>
      <pure_gain name="fcs/rudder-cmd-rad">
        <input>fcs/rudder-cmd-limited</input>
        <gain>fcs/rudder-cmd-max-rad</gain>
      </pure_gain>
      <actuator name="fcs/rudder-actuator">
        <input>fcs/rudder-cmd-rad</input>
        <lag> fcs/actuator-bandwidth-rad_s </lag>
        <rate_limit> fcs/rudder-rate-limit-rad_s </rate_limit>
        <output>fcs/rudder-pos-rad</output>
      </actuator>
    </channel>
  </flight_control>

  <aerodynamics>
    <!-- Forces in wind axes (LIFT, DRAG, SIDE), moments in body axes (ROLL, PITCH, YAW), all about
         AERORP = 25 % MAC. Tables over alpha in degrees, surfaces in radians. JSBSim clamps a table
         outside its breakpoints: derivatives hold their alpha = 0 / 12 deg values beyond. -->
    <axis name="LIFT">
      <function name="aero/force/CL_alpha">
        <description>Lift, clean, beta = 0, stabilizer 0 (table over alpha)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
              -8         -0.56
              -6        -0.475
              -4         -0.33
              -2        -0.154
               0         0.022
               2        0.2031
               4        0.3754
               6        0.5409
               8        0.6969
              10        0.8469
              12        0.9246
              14          0.95
              16         0.935
              18           0.9
              20          0.87
              25          0.83
              30          0.82
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/force/CL_qhat">
        <description>Lift due to pitch rate qhat = q cbar/(2V)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/ci2vel</property>
          <property>velocities/q-aero-rad_sec</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0          22.3
               2         23.62
               4         24.96
               6         33.59
               8         42.32
              10         48.85
              12         49.71
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/force/CL_elevator">
        <description>Lift due to elevator (per deg, TE down +)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>fcs/elevator-pos-rad</property>
          <value>57.2958</value>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0      0.008217
               2      0.008285
               4      0.008341
               6      0.008338
               8      0.008267
              10       0.00812
              12      0.007797
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/force/CL_stabilizer">
        <description>Lift due to stabilizer (per deg, derived: Cm_stab x CL_elev/Cm_elev)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>fcs/stabilizer-pos-rad</property>
          <value>57.2958</value>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0     0.0142679
               2      0.014849
               4     0.0151796
               6      0.015219
               8     0.0151928
              10     0.0150796
              12     0.0144907
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/force/CL_right_aileron">
        <description>CL due to the right aileron (figures' deflection table at alpha 4 deg)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar lookup="row">fcs/right-aileron-pos-rad</independentVar>
            <tableData>
             -0.349066     -0.0321
             -0.174533     -0.0088
                     0           0
              0.174533      0.0298
              0.349066      0.0417
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/force/CL_left_aileron">
        <description>CL due to the left aileron (mirror image of the right), times its effectiveness (0 when the tip is lost)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar lookup="row">fcs/left-aileron-pos-rad</independentVar>
            <tableData>
             -0.349066     -0.0321
             -0.174533     -0.0088
                     0           0
              0.174533      0.0298
              0.349066      0.0417
            </tableData>
          </table>
          <value>1</value>
          <property>damage/left-aileron-effectiveness</property>
        </product>
      </function>
      <function name="aero/force/CL_right_spoiler">
        <description>CL due to the right roll spoiler (up +)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar lookup="row">fcs/right-spoiler-pos-rad</independentVar>
            <tableData>
                     0           0
              0.523599     -0.1002
               1.13446     -0.2219
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/force/CL_left_spoiler">
        <description>CL due to the left roll spoiler (mirror image)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar lookup="row">fcs/left-spoiler-pos-rad</independentVar>
            <tableData>
                     0           0
              0.523599     -0.1002
               1.13446     -0.2219
            </tableData>
          </table>
          <value>1</value>
        </product>
      </function>
      <function name="aero/force/CL_rudder">
        <description>Lift due to rudder (even in deflection)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar lookup="row">fcs/rudder-pos-rad</independentVar>
            <tableData>
             -0.523599      0.0039
             -0.174533      0.0148
                     0           0
              0.174533      0.0148
              0.523599      0.0039
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/force/CL_damage">
        <description>Lift increment of the 25 % left wing-tip loss</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>damage/left-wingtip-loss</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0      0.002915
               2      -0.02228
               4      -0.04043
               6      -0.05451
               8      -0.05819
              10      -0.07817
              12       -0.0643
            </tableData>
          </table>
        </product>
      </function>
    </axis>
    <axis name="DRAG">
      <function name="aero/force/CD_alpha">
        <description>Drag, clean, beta = 0 (table over alpha)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
              -8         0.048
              -6          0.04
              -4         0.034
              -2        0.0298
               0       0.02839
               2       0.03096
               4       0.03595
               6       0.05827
               8       0.06883
              10       0.08405
              12        0.1453
              14         0.195
              16          0.24
              18         0.285
              20          0.33
              25          0.45
              30          0.57
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/force/CD_right_aileron">
        <description>CD due to the right aileron (figures' deflection table at alpha 4 deg)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar lookup="row">fcs/right-aileron-pos-rad</independentVar>
            <tableData>
             -0.349066     -0.0002
             -0.174533      -0.002
                     0           0
              0.174533     -0.0013
              0.349066      0.0027
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/force/CD_left_aileron">
        <description>CD due to the left aileron (mirror image of the right), times its effectiveness (0 when the tip is lost)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar lookup="row">fcs/left-aileron-pos-rad</independentVar>
            <tableData>
             -0.349066     -0.0002
             -0.174533      -0.002
                     0           0
              0.174533     -0.0013
              0.349066      0.0027
            </tableData>
          </table>
          <value>1</value>
          <property>damage/left-aileron-effectiveness</property>
        </product>
      </function>
      <function name="aero/force/CD_right_spoiler">
        <description>CD due to the right roll spoiler (up +)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar lookup="row">fcs/right-spoiler-pos-rad</independentVar>
            <tableData>
                     0           0
              0.523599      0.0067
               1.13446      0.0286
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/force/CD_left_spoiler">
        <description>CD due to the left roll spoiler (mirror image)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar lookup="row">fcs/left-spoiler-pos-rad</independentVar>
            <tableData>
                     0           0
              0.523599      0.0067
               1.13446      0.0286
            </tableData>
          </table>
          <value>1</value>
        </product>
      </function>
      <function name="aero/force/CD_rudder">
        <description>Drag due to rudder (even in deflection)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar lookup="row">fcs/rudder-pos-rad</independentVar>
            <tableData>
             -0.523599      0.0174
             -0.174533      0.0015
                     0           0
              0.174533      0.0015
              0.523599      0.0174
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/force/CD_damage">
        <description>Drag increment of the 25 % left wing-tip loss</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>damage/left-wingtip-loss</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0     0.0003966
               2    -0.0009226
               4    -0.0005804
               6    -0.0007638
               8      0.002034
              10     -0.002226
              12      -0.01134
            </tableData>
          </table>
        </product>
      </function>
    </axis>
    <axis name="SIDE">
      <function name="aero/force/CY_beta">
        <description>Side force due to sideslip</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/beta-rad</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0       -0.9931
               2        -1.001
               4        -1.011
               6        -1.017
               8        -1.021
              10        -1.017
              12        -1.003
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/force/CY_rhat">
        <description>Side force due to yaw rate rhat = r b/(2V)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/bi2vel</property>
          <property>velocities/r-aero-rad_sec</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0         0.809
               2        0.8239
               4        0.8388
               6        0.8466
               8        0.8543
              10        0.8939
              12        0.9172
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/force/CY_rudder">
        <description>Side force due to rudder (derivative x effective deflection)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0      0.005814
               2      0.005838
               4      0.005896
               6      0.005959
               8         0.006
              10      0.005984
              12      0.005906
            </tableData>
          </table>
          <table>
            <independentVar lookup="row">fcs/rudder-pos-rad</independentVar>
            <tableData>
             -0.523599    -22.3881
             -0.174533    -10.0068
                     0           0
              0.174533     10.0068
              0.523599     22.3881
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/force/CY_right_aileron">
        <description>CY due to the right aileron (figures' deflection table at alpha 4 deg)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar lookup="row">fcs/right-aileron-pos-rad</independentVar>
            <tableData>
             -0.349066           0
             -0.174533     -0.0004
                     0           0
              0.174533     -0.0036
              0.349066     -0.0077
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/force/CY_left_aileron">
        <description>CY due to the left aileron (mirror image of the right), times its effectiveness (0 when the tip is lost)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar lookup="row">fcs/left-aileron-pos-rad</independentVar>
            <tableData>
             -0.349066           0
             -0.174533     -0.0004
                     0           0
              0.174533     -0.0036
              0.349066     -0.0077
            </tableData>
          </table>
          <value>-1</value>
          <property>damage/left-aileron-effectiveness</property>
        </product>
      </function>
      <function name="aero/force/CY_right_spoiler">
        <description>CY due to the right roll spoiler (up +)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar lookup="row">fcs/right-spoiler-pos-rad</independentVar>
            <tableData>
                     0           0
              0.523599     -0.0048
               1.13446     -0.0103
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/force/CY_left_spoiler">
        <description>CY due to the left roll spoiler (mirror image)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <table>
            <independentVar lookup="row">fcs/left-spoiler-pos-rad</independentVar>
            <tableData>
                     0           0
              0.523599     -0.0048
               1.13446     -0.0103
            </tableData>
          </table>
          <value>-1</value>
        </product>
      </function>
      <function name="aero/force/CY_damage">
        <description>Side force increment of the 25 % left wing-tip loss</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>damage/left-wingtip-loss</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0    -0.0009001
               2     -0.001226
               4     -0.002592
               6      -0.00379
               8      -0.00634
              10      -0.00685
              12      -0.00762
            </tableData>
          </table>
        </product>
      </function>
    </axis>
    <axis name="ROLL">
      <function name="aero/moment/Cl_beta">
        <description>Roll due to sideslip</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/beta-rad</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0       -0.1271
               2        -0.136
               4        -0.142
               6       -0.1466
               8       -0.1472
              10       -0.1584
              12       -0.1271
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/moment/Cl_beta_damage">
        <description>Roll due to sideslip, increment of the wing-tip loss</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>damage/left-wingtip-loss</property>
          <property>aero/beta-rad</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0       0.01164
               2       0.01144
               4       0.01167
               6        0.0109
               8       0.01184
              10        0.0148
              12      -0.01168
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/moment/Cl_phat">
        <description>Roll damping phat = p b/(2V), scaled by the damage factor</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/bi2vel</property>
          <property>velocities/p-aero-rad_sec</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0       -0.3609
               2       -0.3623
               4       -0.3637
               6        -0.327
               8       -0.2902
              10        -0.119
              12       0.01696
            </tableData>
          </table>
          <difference>
            <value>1</value>
            <product>
              <property>damage/left-wingtip-loss</property>
              <difference>
                <value>1</value>
                <table>
                  <independentVar lookup="row">aero/alpha-deg</independentVar>
                  <tableData>
                     0        0.7232
                     2        0.7277
                     4        0.7323
                     6        0.7521
                     8         0.772
                    10        0.9179
                    12        0.7292
                  </tableData>
                </table>
              </difference>
            </product>
          </difference>
        </product>
      </function>
      <function name="aero/moment/Cl_rhat">
        <description>Roll due to yaw rate</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/bi2vel</property>
          <property>velocities/r-aero-rad_sec</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0       0.07169
               2       0.09784
               4         0.124
               6        0.1594
               8        0.1948
              10        0.3193
              12        0.3549
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/moment/Cl_rudder">
        <description>Roll due to rudder</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0     0.0005383
               2     0.0005315
               4     0.0005129
               6       0.00049
               8     0.0004766
              10     0.0005143
              12     0.0005698
            </tableData>
          </table>
          <table>
            <independentVar lookup="row">fcs/rudder-pos-rad</independentVar>
            <tableData>
             -0.523599    -21.2517
             -0.174533    -9.94346
                     0           0
              0.174533     9.94346
              0.523599     21.2517
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/moment/Cl_right_aileron">
        <description>Cl due to the right aileron (figures' deflection table at alpha 4 deg)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <table>
            <independentVar lookup="row">fcs/right-aileron-pos-rad</independentVar>
            <tableData>
             -0.349066      0.0149
             -0.174533      0.0079
                     0           0
              0.174533     -0.0057
              0.349066     -0.0097
            </tableData>
          </table>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0       1.05615
               2        1.0438
               4             1
               6      0.900485
               8      0.815376
              10      0.741144
              12      0.548141
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/moment/Cl_left_aileron">
        <description>Cl due to the left aileron (mirror image of the right), times its effectiveness (0 when the tip is lost)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <table>
            <independentVar lookup="row">fcs/left-aileron-pos-rad</independentVar>
            <tableData>
             -0.349066      0.0149
             -0.174533      0.0079
                     0           0
              0.174533     -0.0057
              0.349066     -0.0097
            </tableData>
          </table>
          <value>-1</value>
          <property>damage/left-aileron-effectiveness</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0       1.05615
               2        1.0438
               4             1
               6      0.900485
               8      0.815376
              10      0.741144
              12      0.548141
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/moment/Cl_right_spoiler">
        <description>Cl due to the right roll spoiler (up +)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <table>
            <independentVar lookup="row">fcs/right-spoiler-pos-rad</independentVar>
            <tableData>
                     0           0
              0.523599      0.0209
               1.13446       0.041
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/moment/Cl_left_spoiler">
        <description>Cl due to the left roll spoiler (mirror image)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <table>
            <independentVar lookup="row">fcs/left-spoiler-pos-rad</independentVar>
            <tableData>
                     0           0
              0.523599      0.0209
               1.13446       0.041
            </tableData>
          </table>
          <value>-1</value>
        </product>
      </function>
      <function name="aero/moment/Cl_damage">
        <description>Rolling moment increment of the wing-tip loss (left wing down)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>damage/left-wingtip-loss</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0     0.0006997
               2     -0.005324
               4      -0.01105
               6      -0.01636
               8      -0.02073
              10      -0.02415
              12      -0.02148
            </tableData>
          </table>
        </product>
      </function>
    </axis>
    <axis name="PITCH">
      <function name="aero/moment/Cm_alpha">
        <description>Pitching moment about 25 % MAC, clean, stabilizer 0</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
              -8          0.38
              -6          0.33
              -4        0.2718
              -2        0.2137
               0        0.1556
               2        0.1024
               4       0.04596
               6      -0.01165
               8       -0.0526
              10      -0.08117
              12       -0.1123
              14        -0.136
              16        -0.158
              18        -0.178
              20        -0.198
              25        -0.245
              30         -0.29
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/moment/Cm_qhat">
        <description>Pitch damping</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <property>aero/ci2vel</property>
          <property>velocities/q-aero-rad_sec</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0        -44.89
               2        -43.26
               4        -41.63
               6        -40.03
               8        -38.43
              10         -34.5
              12        -32.11
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/moment/Cm_elevator">
        <description>Pitch due to elevator (per deg, TE down +)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <property>fcs/elevator-pos-rad</property>
          <value>57.2958</value>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0      -0.03289
               2      -0.03264
               4       -0.0322
               6      -0.03199
               8      -0.03156
              10      -0.03051
              12      -0.02954
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/moment/Cm_stabilizer">
        <description>Pitch due to stabilizer (per deg, TE down +)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <property>fcs/stabilizer-pos-rad</property>
          <value>57.2958</value>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0      -0.05711
               2       -0.0585
               4       -0.0586
               6      -0.05839
               8        -0.058
              10      -0.05666
              12       -0.0549
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/moment/Cm_damage">
        <description>Pitching moment increment of the wing-tip loss</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <property>damage/left-wingtip-loss</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0     -0.003443
               2      0.007222
               4       0.02097
               6       0.03042
               8       0.04148
              10       0.04597
              12       0.04416
            </tableData>
          </table>
        </product>
      </function>
    </axis>
    <axis name="YAW">
      <function name="aero/moment/Cn_beta">
        <description>Yaw due to sideslip</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/beta-rad</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0        0.2217
               2        0.2203
               4        0.2176
               6        0.2136
               8        0.2076
              10        0.1923
              12        0.1952
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/moment/Cn_beta_damage">
        <description>Yaw due to sideslip, increment of the wing-tip loss</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>damage/left-wingtip-loss</property>
          <property>aero/beta-rad</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0    -0.0003951
               2      0.002775
               4      0.004141
               6      0.005025
               8       0.00434
              10       0.01331
              12     -0.003602
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/moment/Cn_phat">
        <description>Yaw due to roll rate</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/bi2vel</property>
          <property>velocities/p-aero-rad_sec</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0     -0.002291
               2      -0.03073
               4      -0.05916
               6        -0.074
               8      -0.08884
              10        0.0618
              12       0.07336
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/moment/Cn_rhat">
        <description>Yaw damping</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/bi2vel</property>
          <property>velocities/r-aero-rad_sec</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0       -0.3088
               2       -0.3141
               4       -0.3193
               6       -0.3262
               8       -0.3331
              10       -0.3218
              12        -0.377
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/moment/Cn_rudder">
        <description>Yaw due to rudder</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0     -0.003004
               2     -0.002983
               4     -0.002956
               6     -0.002939
               8     -0.002925
              10     -0.002896
              12     -0.002829
            </tableData>
          </table>
          <table>
            <independentVar lookup="row">fcs/rudder-pos-rad</independentVar>
            <tableData>
             -0.523599    -22.8687
             -0.174533    -10.0135
                     0           0
              0.174533     10.0135
              0.523599     22.8687
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/moment/Cn_right_aileron">
        <description>Cn due to the right aileron (figures' deflection table at alpha 4 deg)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <table>
            <independentVar lookup="row">fcs/right-aileron-pos-rad</independentVar>
            <tableData>
             -0.349066      0.0016
             -0.174533      0.0009
                     0           0
              0.174533      0.0005
              0.349066      0.0008
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/moment/Cn_left_aileron">
        <description>Cn due to the left aileron (mirror image of the right), times its effectiveness (0 when the tip is lost)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <table>
            <independentVar lookup="row">fcs/left-aileron-pos-rad</independentVar>
            <tableData>
             -0.349066      0.0016
             -0.174533      0.0009
                     0           0
              0.174533      0.0005
              0.349066      0.0008
            </tableData>
          </table>
          <value>-1</value>
          <property>damage/left-aileron-effectiveness</property>
        </product>
      </function>
      <function name="aero/moment/Cn_aileron_alpha">
        <description>alpha dependence of the aileron yaw derivative about its alpha 4 deg value (right - left mirror)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0    1.9003e-05
               2       5.4e-06
               4             0
               6    -1.805e-05
               8    -1.781e-05
              10    1.2143e-05
              12     2.883e-05
            </tableData>
          </table>
          <difference>
            <property>fcs/right-aileron-pos-rad</property>
            <product>
              <property>fcs/left-aileron-pos-rad</property>
              <property>damage/left-aileron-effectiveness</property>
            </product>
          </difference>
          <value>57.2958</value>
        </product>
      </function>
      <function name="aero/moment/Cn_right_spoiler">
        <description>Cn due to the right roll spoiler (up +)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <table>
            <independentVar lookup="row">fcs/right-spoiler-pos-rad</independentVar>
            <tableData>
                     0           0
              0.523599      0.0067
               1.13446      0.0169
            </tableData>
          </table>
        </product>
      </function>
      <function name="aero/moment/Cn_left_spoiler">
        <description>Cn due to the left roll spoiler (mirror image)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <table>
            <independentVar lookup="row">fcs/left-spoiler-pos-rad</independentVar>
            <tableData>
                     0           0
              0.523599      0.0067
               1.13446      0.0169
            </tableData>
          </table>
          <value>-1</value>
        </product>
      </function>
      <function name="aero/moment/Cn_damage">
        <description>Yawing moment increment of the wing-tip loss</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>damage/left-wingtip-loss</property>
          <table>
            <independentVar lookup="row">aero/alpha-deg</independentVar>
            <tableData>
               0     0.0006089
               2     0.0004501
               4    -0.0004075
               6      -0.00148
               8     -0.002736
              10     -0.002309
              12    -0.0006336
            </tableData>
          </table>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
