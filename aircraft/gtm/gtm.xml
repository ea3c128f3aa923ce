<?xml version="1.0"?>
<!--
  GTM-like twin-jet transport, full scale (a dynamic scale-up of NASA's 5.5 % GTM T2), with the
  six damage cases of NASA's GTM simulation (Systems/damage.xml). Sources of every number,
  conventions and the damage models: README.md next to this file. The alpha-beta tables are
  written by tools/gtm_aero_tables.py (blocks marked "generated"); everything else is written
  by hand.

  Structural frame (JSBSim): x aft from the nose, y right, z up, inches.
  Nominal CG 21.99 % MAC = x 1093.99 in; aerodynamic reference (AERORP) 25 % MAC = x 1100 in.
-->
<fdm_config name="gtm" version="2.0" release="ALPHA">

  <fileheader>
    <author>gtm-adaptive</author>
    <filecreationdate>2026-12-12</filecreationdate>
    <version>2.0</version>
    <description>GTM-like twin-jet transport with the six GTM damage cases (damage/case-cmd)</description>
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
    right roll spoiler up. The elevator has a left and a right half, each with its own actuator,
    both driven by fcs/elevator-cmd-norm; fcs/elevator-pos-rad is their mean. The stabilizer is
    one actuator; fcs/left-stabilizer-pos-rad and fcs/right-stabilizer-pos-rad are its halves.
  -->
  <flight_control name="gtm-fcs">
    <property value="0.3490659">fcs/aileron-cmd-max-rad</property>
    <property value="0.5235988">fcs/elevator-cmd-max-rad</property>
    <property value="0.5235988">fcs/rudder-cmd-max-rad</property>
    <property value="0.1745329">fcs/stabilizer-cmd-max-rad</property>
    <property value="0.6981317">fcs/roll-spoiler-max-rad</property>
    <!-- Offsets added after the actuators of the surfaces a damage case can lose, so that a test
         can deflect one of them alone; nothing else writes them. -->
    <property value="0.0">fcs/left-aileron-test-offset-rad</property>
    <property value="0.0">fcs/left-elevator-test-offset-rad</property>
    <property value="0.0">fcs/left-stabilizer-test-offset-rad</property>
    <property value="0.0">fcs/rudder-test-offset-rad</property>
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
      <actuator name="fcs/left-elevator-actuator">
        <input>fcs/elevator-cmd-rad</input>
        <lag> fcs/actuator-bandwidth-rad_s </lag>
        <rate_limit> fcs/elevator-rate-limit-rad_s </rate_limit>
        <output>fcs/left-elevator-actuator-rad</output>
      </actuator>
      <summer name="fcs/left-elevator-sum">
        <input>fcs/left-elevator-actuator-rad</input>
        <input>fcs/left-elevator-test-offset-rad</input>
        <output>fcs/left-elevator-pos-rad</output>
      </summer>
      <actuator name="fcs/right-elevator-actuator">
        <input>fcs/elevator-cmd-rad</input>
        <lag> fcs/actuator-bandwidth-rad_s </lag>
        <rate_limit> fcs/elevator-rate-limit-rad_s </rate_limit>
        <output>fcs/right-elevator-pos-rad</output>
      </actuator>
      <fcs_function name="fcs/elevator-mean">
        <function>
          <product>
            <value>0.5</value>
            <sum>
              <property>fcs/left-elevator-pos-rad</property>
              <property>fcs/right-elevator-pos-rad</property>
            </sum>
          </product>
        </function>
        <output>fcs/elevator-pos-rad</output>
      </fcs_function>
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
      <summer name="fcs/left-stabilizer-sum">
        <input>fcs/stabilizer-pos-rad</input>
        <input>fcs/left-stabilizer-test-offset-rad</input>
        <output>fcs/left-stabilizer-pos-rad</output>
      </summer>
      <pure_gain name="fcs/right-stabilizer">
        <input>fcs/stabilizer-pos-rad</input>
        <gain>1.0</gain>
        <output>fcs/right-stabilizer-pos-rad</output>
      </pure_gain>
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
        <output>fcs/rudder-actuator-rad</output>
      </actuator>
      <summer name="fcs/rudder-sum">
        <input>fcs/rudder-actuator-rad</input>
        <input>fcs/rudder-test-offset-rad</input>
        <output>fcs/rudder-pos-rad</output>
      </summer>
    </channel>
  </flight_control>

  <!--
    Aerodynamics, all about AERORP = 25 % MAC. Forces in body axes (X forward, Y right, Z down),
    moments in body axes (ROLL, PITCH, YAW). Coefficients are computed first, as functions of
    <aerodynamics> itself (aero/coefficient/..., evaluated in the order written, each only from
    those above it); the axes then apply them with q-bar, S and b or c-bar.

    - The static aerodynamics of the clean aircraft are the GTM database's body-axis tables over
      alpha x beta (generated block "basic"); beyond their alpha range (-5..16 deg) a stall
      extension (block "stall") continues the beta = 0 curves, on top of the end rows.
    - Control and rate effects are the reference figures' (tables over alpha 0..12 deg, held
      beyond): lift and drag terms in stability axes, summed and turned into X and Z with alpha;
      side force and moments directly.
    - The damage cases add their static increments (block "damage", tables over the case's own
      alpha x beta grid, times the case's state), scale the nominal rate terms and add rate
      derivatives (the factors and increments of block "damage"), and remove every effect of the
      surfaces they lose (damage/*-effectiveness, set by Systems/damage.xml).
    Tables clamp outside their breakpoints.
  -->
  <aerodynamics>
    <!-- Spanwise arm of the lift of one elevator half and of one stabilizer half (README.md). -->
    <property value="10.8">aero/elevator-half-arm-ft</property>
    <property value="11.3">aero/stabilizer-half-arm-ft</property>

    <function name="aero/sin-alpha">
      <sin><property>aero/alpha-rad</property></sin>
    </function>
    <function name="aero/cos-alpha">
      <cos><property>aero/alpha-rad</property></cos>
    </function>

    <!-- generated by tools/gtm_aero_tables.py: begin basic (do not edit) -->
    <function name="aero/coefficient/CX_basic">
      <description>CX of the clean aircraft, body axes, about 25 % MAC, stabilizer 0 (database alpha x beta)</description>
      <table>
        <independentVar lookup="row">aero/alpha-deg</independentVar>
        <independentVar lookup="column">aero/beta-deg</independentVar>
        <tableData>
                               -12             -10              -8              -6              -4              -2               0               2               4               6               8              10              12
                -5  -0.01542055803   -0.0159976234  -0.01646396882  -0.01682307367  -0.01707764414  -0.01722961322  -0.01728014072  -0.01722961322  -0.01707764414  -0.01682307367  -0.01646396882   -0.0159976234  -0.01542055803
                 0  -0.02325689412  -0.02479143021  -0.02606943033  -0.02707741212  -0.02780488931   -0.0282443717  -0.02839136517   -0.0282443717  -0.02780488931  -0.02707741212  -0.02606943033  -0.02479143021  -0.02325689412
                 2  -0.01928511819  -0.02065883467  -0.02179669897  -0.02269036242   -0.0233333316  -0.02372096837  -0.02385048984  -0.02372096837   -0.0233333316  -0.02269036242  -0.02179669897  -0.02065883467  -0.01928511819
                 4 -0.005980989153 -0.007095711272  -0.00801710033 -0.008739550114 -0.009258700237 -0.009571436136 -0.009675889074 -0.009571436136 -0.009258700237 -0.008739550114  -0.00801710033 -0.007095711272 -0.005980989153
                 6 0.0004070328204 -0.000207012609 -0.0007019225473 -0.001072664593 -0.001315324656 -0.001427106957  -0.00140633403 -0.001252446719 -0.0009660041783 -0.0005486838766 -3.281592103e-06  0.000666288585  0.001454994253
                 8    0.0287059186   0.02864626861   0.02861258202   0.02860990224   0.02864215194   0.02871213301    0.0288215266   0.02897089308   0.02915967208   0.02938618245   0.02964762229   0.02994006895   0.03025847901
                 9   0.03722694935   0.03789387234    0.0385049904    0.0390573936   0.03954817206   0.03997441584   0.04033321505   0.04062165979   0.04083684013   0.04097584617   0.04103576801   0.04101369573   0.04090671944
                10   0.05902473397   0.06009729924   0.06110636696   0.06204173042    0.0628921341   0.06364553584   0.06428936911   0.06481080517   0.06519701525   0.06543543283   0.06551401577   0.06542150853   0.06514770439
                11   0.05719824935   0.05856025942   0.05986657243   0.06110412092   0.06225920292   0.06331764055   0.06426493866   0.06508644347   0.06576750121   0.06629361673   0.06665061215   0.06682478548   0.06680306929
                12   0.04279979533   0.04397681729   0.04519242068   0.04643266228   0.04768195373    0.0489232503   0.05013823967   0.05130753077   0.05241084249   0.05342719254   0.05433508616   0.05511270498   0.05573809576
                13   0.03329738051   0.03341002422   0.03356460608   0.03376410782    0.0340097183    0.0343008335   0.03463505651   0.03500819755   0.03541427393    0.0358455101   0.03629233763   0.03674339519   0.03718552857
                14   0.02511271828   0.02453392715   0.02403952853   0.02364217673   0.02335170311   0.02317511607    0.0231166011   0.02317752072   0.02335641453   0.02364899916   0.02404816831   0.02454399274   0.02512372027
                15   0.01688421462   0.01583943332   0.01495168687    0.0142407305   0.01372192939   0.01340625867   0.01330030342   0.01340625867   0.01372192939    0.0142407305   0.01495168687   0.01583943332   0.01688421462
                16  0.009291960749  0.007734930186  0.006416326815  0.005362952201  0.004595652004  0.004129315983  0.003972877992  0.004129315983  0.004595652004  0.005362952201  0.006416326815  0.007734930186  0.009291960749
        </tableData>
      </table>
    </function>
    <function name="aero/coefficient/CY_basic">
      <description>CY of the clean aircraft, body axes, about 25 % MAC, stabilizer 0 (database alpha x beta)</description>
      <table>
        <independentVar lookup="row">aero/alpha-deg</independentVar>
        <independentVar lookup="column">aero/beta-deg</independentVar>
        <tableData>
                               -12             -10              -8              -6              -4              -2               0               2               4               6               8              10              12
                -5    0.2062328571    0.1718607143    0.1374885714    0.1031164286   0.06874428571   0.03437214286               0  -0.03437214286  -0.06874428571   -0.1031164286   -0.1374885714   -0.1718607143   -0.2062328571
                 0    0.2079889476     0.173324123    0.1386592984    0.1039944738   0.06932964919    0.0346648246               0   -0.0346648246  -0.06932964919   -0.1039944738   -0.1386592984    -0.173324123   -0.2079889476
                 2    0.2096472685    0.1747060571    0.1397648456    0.1048236342   0.06988242282   0.03494121141               0  -0.03494121141  -0.06988242282   -0.1048236342   -0.1397648456   -0.1747060571   -0.2096472685
                 4    0.2116852247     0.176404354    0.1411234832    0.1058426124   0.07056174158   0.03528087079               0  -0.03528087079  -0.07056174158   -0.1058426124   -0.1411234832    -0.176404354   -0.2116852247
                 6    0.2130496082    0.1775413402    0.1420330722    0.1065248041   0.07101653608   0.03550826804               0  -0.03550826804  -0.07101653608   -0.1065248041   -0.1420330722   -0.1775413402   -0.2130496082
                 8    0.2138233514    0.1781861262     0.142548901    0.1069116757   0.07127445048   0.03563722524               0  -0.03563722524  -0.07127445048   -0.1069116757    -0.142548901   -0.1781861262   -0.2138233514
                 9    0.2138356939    0.1781964116    0.1425571293     0.106917847   0.07127856464   0.03563928232               0  -0.03563928232  -0.07127856464    -0.106917847   -0.1425571293   -0.1781964116   -0.2138356939
                10    0.2130706946    0.1775589122    0.1420471297    0.1065353473   0.07102356487   0.03551178243               0  -0.03551178243  -0.07102356487   -0.1065353473   -0.1420471297   -0.1775589122   -0.2130706946
                11    0.2117456769    0.1764547308    0.1411637846    0.1058728385   0.07058189231   0.03529094616               0  -0.03529094616  -0.07058189231   -0.1058728385   -0.1411637846   -0.1764547308   -0.2117456769
                12     0.210147593    0.1751229942    0.1400983953    0.1050737965   0.07004919767   0.03502459884               0  -0.03502459884  -0.07004919767   -0.1050737965   -0.1400983953   -0.1751229942    -0.210147593
                13    0.2088075306    0.1740062755    0.1392050204    0.1044037653   0.06960251018   0.03480125509               0  -0.03480125509  -0.06960251018   -0.1044037653   -0.1392050204   -0.1740062755   -0.2088075306
                14    0.2080108813    0.1733424011    0.1386739209    0.1040054407   0.06933696044   0.03466848022               0  -0.03466848022  -0.06933696044   -0.1040054407   -0.1386739209   -0.1733424011   -0.2080108813
                15    0.2080563288     0.173380274    0.1387042192    0.1040281644   0.06935210959   0.03467605479               0  -0.03467605479  -0.06935210959   -0.1040281644   -0.1387042192    -0.173380274   -0.2080563288
                16    0.2090527078    0.1742105898    0.1393684718    0.1045263539   0.06968423592   0.03484211796               0  -0.03484211796  -0.06968423592   -0.1045263539   -0.1393684718   -0.1742105898   -0.2090527078
        </tableData>
      </table>
    </function>
    <function name="aero/coefficient/CZ_basic">
      <description>CZ of the clean aircraft, body axes, about 25 % MAC, stabilizer 0 (database alpha x beta)</description>
      <table>
        <independentVar lookup="row">aero/alpha-deg</independentVar>
        <independentVar lookup="column">aero/beta-deg</independentVar>
        <tableData>
                               -12             -10              -8              -6              -4              -2               0               2               4               6               8              10              12
                -5    0.3748967669    0.3848651558    0.3933223184    0.4000875299    0.4050202266    0.4080200057    0.4090266255    0.4080200057    0.4050202266    0.4000875299    0.3933223184    0.3848651558    0.3748967669
                 0  -0.04461003241  -0.03816178177   -0.0325852759  -0.02806091346  -0.02472900453  -0.02268977058   -0.0220033445  -0.02268977058  -0.02472900453  -0.02806091346   -0.0325852759  -0.03816178177  -0.04461003241
                 2   -0.2124342523   -0.2101469477   -0.2080934801   -0.2063830715   -0.2051006723   -0.2043069612   -0.2040383456   -0.2043069612   -0.2051006723   -0.2063830715   -0.2080934801   -0.2101469477   -0.2124342523
                 4   -0.3789418099   -0.3785992252   -0.3781517692   -0.3776997374   -0.3773211377     -0.37707169   -0.3769848261     -0.37707169   -0.3773211377   -0.3776997374   -0.3781517692   -0.3785992252   -0.3789418099
                 6   -0.5412177895   -0.5423623688   -0.5431174936   -0.5435919733   -0.5438704377   -0.5440133365   -0.5440569394   -0.5440133365   -0.5438704377   -0.5435919733   -0.5431174936   -0.5423623688   -0.5412177895
                 8   -0.6904044044   -0.6934857904   -0.6958421445   -0.6975723346   -0.6987532581   -0.6994398415   -0.6996650409   -0.6994398415   -0.6987532581   -0.6975723346   -0.6958421445   -0.6934857904   -0.6904044044
                 9   -0.7615226523   -0.7676391787    -0.772568843   -0.7763565049   -0.7790370555    -0.780635417   -0.7811665427    -0.780635417   -0.7790370555   -0.7763565049    -0.772568843   -0.7676391787   -0.7615226523
                10   -0.8245688748   -0.8319739785   -0.8379948826   -0.8426542774   -0.8459698108   -0.8479540886   -0.8486146741   -0.8479540886   -0.8459698108   -0.8426542774   -0.8379948826   -0.8319739785   -0.8245688748
                11   -0.8741328168   -0.8825977473   -0.8895235996   -0.8949103736   -0.8987580693   -0.9010666867   -0.9018362259   -0.9010666867   -0.8987580693   -0.8949103736   -0.8895235996   -0.8825977473   -0.8741328168
                12   -0.9068391194   -0.9153303968   -0.9222778055   -0.9276813457   -0.9315410172   -0.9338568201   -0.9346287544   -0.9338568201   -0.9315410172   -0.9276813457   -0.9222778055   -0.9153303968   -0.9068391194
                13   -0.9316218146   -0.9400355311   -0.9469194809   -0.9522736641   -0.9560980807   -0.9583927306    -0.959157614   -0.9583927306   -0.9560980807   -0.9522736641   -0.9469194809   -0.9400355311   -0.9316218146
                14   -0.9566152287   -0.9649151768   -0.9717060435   -0.9769878287   -0.9807605324   -0.9830241546   -0.9837786953   -0.9830241546   -0.9807605324   -0.9769878287   -0.9717060435   -0.9649151768   -0.9566152287
                15   -0.9819877004   -0.9901735062   -0.9968709837    -1.002080133    -1.005800954    -1.008033446     -1.00877761    -1.008033446    -1.005800954    -1.002080133   -0.9968709837   -0.9901735062   -0.9819877004
                16    -1.003710974    -1.011793639    -1.018406728    -1.023550242     -1.02722418    -1.029428543    -1.030163331    -1.029428543     -1.02722418    -1.023550242    -1.018406728    -1.011793639    -1.003710974
        </tableData>
      </table>
    </function>
    <function name="aero/coefficient/Cl_basic">
      <description>Cl of the clean aircraft, body axes, about 25 % MAC, stabilizer 0 (database alpha x beta)</description>
      <table>
        <independentVar lookup="row">aero/alpha-deg</independentVar>
        <independentVar lookup="column">aero/beta-deg</independentVar>
        <tableData>
                               -12             -10              -8              -6              -4              -2               0               2               4               6               8              10              12
                -5   0.02003765607   0.01705681817   0.01388028675   0.01054720052  0.007096698188  0.003567918445               0 -0.003567918445 -0.007096698188  -0.01054720052  -0.01388028675  -0.01705681817  -0.02003765607
                 0   0.02521174212    0.0213781851   0.01734368263   0.01314842379  0.008832597681  0.004436393386               0 -0.004436393386 -0.008832597681  -0.01314842379  -0.01734368263   -0.0213781851  -0.02521174212
                 2   0.02706305055    0.0229266763   0.01858622886   0.01408252287  0.009456372975  0.004748593806               0 -0.004748593806 -0.009456372975  -0.01408252287  -0.01858622886   -0.0229266763  -0.02706305055
                 4   0.02830608096   0.02396302704   0.01941563154   0.01470476277  0.009871289042   0.00495607868               0  -0.00495607868 -0.009871289042  -0.01470476277  -0.01941563154  -0.02396302704  -0.02830608096
                 6   0.02932095154   0.02479712225   0.02007529517   0.01519506984   0.01019604582  0.005117822692               0 -0.005117822692  -0.01019604582  -0.01519506984  -0.02007529517  -0.02479712225  -0.02932095154
                 8   0.02952654131   0.02494511674      0.02017842   0.01526350552   0.01023742774  0.005137241087               0 -0.005137241087  -0.01023742774  -0.01526350552     -0.02017842  -0.02494511674  -0.02952654131
                 9   0.03121892173   0.02659802639   0.02166644883   0.01647941229    0.0110967488  0.005581747025               0 -0.005581747025   -0.0110967488  -0.01647941229  -0.02166644883  -0.02659802639  -0.03121892173
                10   0.03051085798   0.02610221998   0.02133533339   0.01627109379   0.01097756619  0.005528192667               0 -0.005528192667  -0.01097756619  -0.01627109379  -0.02133533339  -0.02610221998  -0.03051085798
                11   0.02853848808   0.02449626371   0.02007771515   0.01534487308   0.01036859095   0.00522633928               0  -0.00522633928  -0.01036859095  -0.01534487308  -0.02007771515  -0.02449626371  -0.02853848808
                12   0.02413136137   0.02073470441   0.01701132113   0.01301224497  0.008798050585  0.004436468534               0 -0.004436468534 -0.008798050585  -0.01301224497  -0.01701132113  -0.02073470441  -0.02413136137
                13   0.01941160028   0.01671884352     0.013745485   0.01053233232  0.007130401563  0.003598365212               0 -0.003598365212 -0.007130401563  -0.01053233232    -0.013745485  -0.01671884352  -0.01941160028
                14   0.01366531033   0.01163788646  0.009484367557  0.007219634286  0.004865459541  0.002448785387               0 -0.002448785387 -0.004865459541 -0.007219634286 -0.009484367557  -0.01163788646  -0.01366531033
                15   0.01014572917  0.008543434298  0.006900911098  0.005218073568  0.003500256821  0.001756861798               0 -0.001756861798 -0.003500256821 -0.005218073568 -0.006900911098 -0.008543434298  -0.01014572917
                16  0.007418027352  0.006150687687  0.004906911217  0.003675332167  0.002449020184  0.001224371485               0 -0.001224371485 -0.002449020184 -0.003675332167 -0.004906911217 -0.006150687687 -0.007418027352
        </tableData>
      </table>
    </function>
    <function name="aero/coefficient/Cm_basic">
      <description>Cm of the clean aircraft, body axes, about 25 % MAC, stabilizer 0 (database alpha x beta)</description>
      <table>
        <independentVar lookup="row">aero/alpha-deg</independentVar>
        <independentVar lookup="column">aero/beta-deg</independentVar>
        <tableData>
                               -12             -10              -8              -6              -4              -2               0               2               4               6               8              10              12
                -5    0.2714315595    0.2839435856    0.2943343052     0.302511554    0.3084036485    0.3119593861    0.3131480455    0.3119593861    0.3084036485     0.302511554    0.2943343052    0.2839435856    0.2714315595
                 0    0.1123899931    0.1253514826    0.1361182791    0.1445932178    0.1507007258    0.1543868229    0.1556191206    0.1543868229    0.1507007258    0.1445932178    0.1361182791    0.1253514826    0.1123899931
                 2   0.05779462135   0.07114945961   0.08224856648   0.09098848934   0.09728876505      0.10109192    0.1023634698      0.10109192   0.09728876505   0.09098848934   0.08224856648   0.07114945961   0.05779462135
                 4 -0.001073106585   0.01301616271   0.02472838697   0.03395278203   0.04060318241   0.04461804134   0.04596043077   0.04461804134   0.04060318241   0.03395278203   0.02472838697   0.01301616271 -0.001073106585
                 6  -0.05591231218  -0.04263528721  -0.03161050762  -0.02293502892  -0.01668433869  -0.01291235667  -0.01165143468  -0.01291235667  -0.01668433869  -0.02293502892  -0.03161050762  -0.04263528721  -0.05591231218
                 8   -0.1024917633  -0.08757323235  -0.07515316463  -0.06535995828  -0.05829347856   -0.0540250578  -0.05259749539   -0.0540250578  -0.05829347856  -0.06535995828  -0.07515316463  -0.08757323235   -0.1024917633
                 9   -0.1201939202   -0.1035002508  -0.08954043375  -0.07849528529  -0.07050544013  -0.06567135168  -0.06405329197  -0.06567135168  -0.07050544013  -0.07849528529  -0.08954043375   -0.1035002508   -0.1201939202
                10   -0.1434780448   -0.1250211076   -0.1095389225   -0.0972601223   -0.0883625325  -0.08297317134  -0.08116824974  -0.08297317134   -0.0883625325   -0.0972601223   -0.1095389225   -0.1250211076   -0.1434780448
                11   -0.1663543675   -0.1451709706   -0.1273501216   -0.1131852077   -0.1029044192  -0.09667074888  -0.09458199258  -0.09667074888   -0.1029044192   -0.1131852077   -0.1273501216   -0.1451709706   -0.1663543675
                12   -0.1938202216   -0.1698508176   -0.1496280876   -0.1335188713   -0.1218084884   -0.1147007387   -0.1123179021   -0.1147007387   -0.1218084884   -0.1335188713   -0.1496280876   -0.1698508176   -0.1938202216
                13   -0.2087823366   -0.1822727768   -0.1598819295    -0.142030519   -0.1290457756   -0.1211614353   -0.1185177394   -0.1211614353   -0.1290457756    -0.142030519   -0.1598819295   -0.1822727768   -0.2087823366
                14   -0.2518370674   -0.2254011602   -0.2030443104   -0.1852030007   -0.1722167177   -0.1643279518   -0.1616821971   -0.1643279518   -0.1722167177   -0.1852030007   -0.2030443104   -0.2254011602   -0.2518370674
                15   -0.3131302294   -0.2876863195   -0.2661130013   -0.2488636191   -0.2362907739   -0.2286463236    -0.226081383   -0.2286463236   -0.2362907739   -0.2488636191   -0.2661130013   -0.2876863195   -0.3131302294
                16   -0.3785717178   -0.3612522204   -0.3466131542   -0.3349356602   -0.3264384035   -0.3212775738   -0.3195468846   -0.3212775738   -0.3264384035   -0.3349356602   -0.3466131542   -0.3612522204   -0.3785717178
        </tableData>
      </table>
    </function>
    <function name="aero/coefficient/Cn_basic">
      <description>Cn of the clean aircraft, body axes, about 25 % MAC, stabilizer 0 (database alpha x beta)</description>
      <table>
        <independentVar lookup="row">aero/alpha-deg</independentVar>
        <independentVar lookup="column">aero/beta-deg</independentVar>
        <tableData>
                               -12             -10              -8              -6              -4              -2               0               2               4               6               8              10              12
                -5   -0.0446693191  -0.03771718918  -0.03049628293  -0.02306035563  -0.01546316253 -0.007758458896               0  0.007758458896   0.01546316253   0.02306035563   0.03049628293   0.03771718918    0.0446693191
                 0  -0.04452454049  -0.03760149307  -0.03040696783  -0.02299526034  -0.01542066616 -0.007737480862               0  0.007737480862   0.01542066616   0.02299526034   0.03040696783   0.03760149307   0.04452454049
                 2  -0.04423170996  -0.03735938316  -0.03021453371  -0.02285166614  -0.01532528498 -0.007689894755               0  0.007689894755   0.01532528498   0.02285166614   0.03021453371   0.03735938316   0.04423170996
                 4  -0.04368383531  -0.03689719952  -0.02984110732  -0.02256944998  -0.01513611879 -0.007595005038               0  0.007595005038   0.01513611879   0.02256944998   0.02984110732   0.03689719952   0.04368383531
                 6  -0.04291068304   -0.0362366026  -0.02930195849  -0.02215886344  -0.01485943018  -0.00745577146               0   0.00745577146   0.01485943018   0.02215886344   0.02930195849    0.0362366026   0.04291068304
                 8  -0.04174626245  -0.03524051526  -0.02848824267  -0.02153874977  -0.01444134165 -0.007245323361               0  0.007245323361   0.01444134165   0.02153874977   0.02848824267   0.03524051526   0.04174626245
                 9  -0.04036253823  -0.03405972622  -0.02752549001  -0.02080611444  -0.01394788436   -0.0069970846               0    0.0069970846   0.01394788436   0.02080611444   0.02752549001   0.03405972622   0.04036253823
                10  -0.03877036474  -0.03270517299  -0.02642368903  -0.01996917131  -0.01338487828 -0.006714068358               0  0.006714068358   0.01338487828   0.01996917131   0.02642368903   0.03270517299   0.03877036474
                11  -0.03710066784  -0.03127156109  -0.02524917913  -0.01907217699  -0.01277920973 -0.006408932387               0  0.006408932387   0.01277920973   0.01907217699   0.02524917913   0.03127156109   0.03710066784
                12  -0.03837278386   -0.0326232752  -0.02652857958  -0.02015058208    -0.013555936 -0.006814870797               0  0.006814870797     0.013555936   0.02015058208   0.02652857958    0.0326232752   0.03837278386
                13  -0.03743877889  -0.03201458428  -0.02615809271  -0.01994318679  -0.01345213364 -0.006773488781               0  0.006773488781   0.01345213364   0.01994318679   0.02615809271   0.03201458428   0.03743877889
                14  -0.03333866278  -0.02838532716  -0.02311208087  -0.01757384862   -0.0118315934 -0.005950806911               0  0.005950806911    0.0118315934   0.01757384862   0.02311208087   0.02838532716   0.03333866278
                15  -0.02693865341  -0.02273426443  -0.01837839994  -0.01389716513 -0.009319458489 -0.004676273428               0  0.004676273428  0.009319458489   0.01389716513   0.01837839994   0.02273426443   0.02693865341
                16  -0.02248743685  -0.01878936943  -0.01506411726  -0.01131711728  -0.00755380644 -0.003779621696               0  0.003779621696   0.00755380644   0.01131711728   0.01506411726   0.01878936943   0.02248743685
        </tableData>
      </table>
    </function>
    <!-- generated by tools/gtm_aero_tables.py: end basic -->

    <!-- generated by tools/gtm_aero_tables.py: begin stall (do not edit) -->
    <function name="aero/coefficient/CX_stall">
      <description>CX beyond the tables' alpha range (-5 to 16 deg, zero inside): the stall extension</description>
      <table>
        <independentVar lookup="row">aero/alpha-deg</independentVar>
        <tableData>
               -15        9.2e-05
               -10       0.038331
                -8       0.026514
                -5              0
                16              0
                18      -0.008351
                20      -0.018715
                25      -0.034042
                30       -0.04893
        </tableData>
      </table>
    </function>
    <function name="aero/coefficient/CZ_stall">
      <description>CZ beyond the tables' alpha range (-5 to 16 deg, zero inside): the stall extension</description>
      <table>
        <independentVar lookup="row">aero/alpha-deg</independentVar>
        <tableData>
               -15       0.299567
               -10       0.257443
                -8       0.195572
                -5              0
                16              0
                18      -0.004847
                20       0.029792
                25       0.060617
                30       0.040032
        </tableData>
      </table>
    </function>
    <function name="aero/coefficient/Cm_stall">
      <description>Cm beyond the tables' alpha range (-5 to 16 deg, zero inside): the stall extension</description>
      <table>
        <independentVar lookup="row">aero/alpha-deg</independentVar>
        <tableData>
               -15       0.206852
               -10       0.126852
                -8       0.086852
                -5              0
                16              0
                18      -0.040453
                20      -0.080453
                25      -0.180453
                30      -0.280453
        </tableData>
      </table>
    </function>
    <!-- generated by tools/gtm_aero_tables.py: end stall -->

    <!-- generated by tools/gtm_aero_tables.py: begin damage (do not edit) -->
    <function name="aero/coefficient/CX_damage">
      <description>CX increment of the active damage case: per case, its table over the case's alpha x beta grid times its state</description>
      <ifthen>
        <gt><property>damage/state</property><value>0</value></gt>
        <sum>
          <value>0</value>
          <!-- case 1: Rudder Off -->
          <ifthen>
            <gt><property>damage/rudder-loss</property><value>0</value></gt>
            <product>
              <property>damage/rudder-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5   -0.0056732525  -0.00561094125     -0.00554863    -0.004307535     -0.00306644    -0.004307535     -0.00554863  -0.00561094125   -0.0056732525
                        -2    -0.005608556    -0.005405183     -0.00461789    -0.003489195      -0.0023605    -0.003489195     -0.00461789    -0.005405183    -0.005608556
                         0    -0.005565425    -0.004797805    -0.005310375     -0.00486925     -0.00353063     -0.00486925    -0.005310375    -0.004797805    -0.005565425
                         2    -0.005491715    -0.004746485    -0.004877385   -0.0037100625     -0.00254274   -0.0037100625    -0.004877385    -0.004746485    -0.005491715
                         4    -0.005418005    -0.004695165    -0.005169015   -0.0040811575      -0.0029933   -0.0040811575    -0.005169015    -0.004695165    -0.005418005
                         6    -0.005344295    -0.004643845     -0.00510902     -0.00409479     -0.00308056     -0.00409479     -0.00510902    -0.004643845    -0.005344295
                         8    -0.005270585    -0.004592525    -0.004316725    -0.005149945     -0.00419264    -0.005149945    -0.004316725    -0.004592525    -0.005270585
                        10     -0.00484879    -0.004745985     -0.00873397    -0.008680145     -0.00862632    -0.008680145     -0.00873397    -0.004745985     -0.00484879
                        12    -0.004426995    -0.004899445    -0.003202015   -0.0044545475     -0.00570708   -0.0044545475    -0.003202015    -0.004899445    -0.004426995
                        14      -0.0040052    -0.005052905    -0.005023815    -0.005573555     -0.00440367    -0.005573555    -0.005023815    -0.005052905      -0.0040052
                        16  -0.00387232125 -0.003892041667     -0.00356973    -0.003170565      -0.0027714    -0.003170565     -0.00356973 -0.003892041667  -0.00387232125
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 2: Vertical Tail Off -->
          <ifthen>
            <gt><property>damage/vertical-tail-loss</property><value>0</value></gt>
            <product>
              <property>damage/vertical-tail-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5   -0.0016765475  -0.00026392625     0.001148695    0.0013735525      0.00159841    0.0013735525     0.001148695  -0.00026392625   -0.0016765475
                        -2    -0.004138214    -0.002599174     0.001312405    0.0016332175      0.00195403    0.0016332175     0.001312405    -0.002599174    -0.004138214
                         0    -0.005779325     -0.00373461     0.000739065      0.00171974      0.00205183      0.00171974     0.000739065     -0.00373461    -0.005779325
                         2  -0.00558586125  -0.00339827875      0.00113446      0.00158651      0.00203856      0.00158651      0.00113446  -0.00339827875  -0.00558586125
                         4   -0.0053923975   -0.0030619475     0.001074895    0.0015387925      0.00200269    0.0015387925     0.001074895   -0.0030619475   -0.0053923975
                         6  -0.00519893375  -0.00272561625      0.00098764     0.001472125      0.00195661     0.001472125      0.00098764  -0.00272561625  -0.00519893375
                         8     -0.00500547    -0.002389285     0.000937595      0.00224887      0.00208273      0.00224887     0.000937595    -0.002389285     -0.00500547
                        10    -0.004500305 -0.002093946667      0.00088736      0.00104129      0.00119522      0.00104129      0.00088736 -0.002093946667    -0.004500305
                        12     -0.00399514 -0.001798608333     0.004110555    0.0025807225      0.00105089    0.0025807225     0.004110555 -0.001798608333     -0.00399514
                        14    -0.003489975     -0.00150327     -0.00089758     0.001004195      0.00191846     0.001004195     -0.00089758     -0.00150327    -0.003489975
                        16  -0.00312008125 -0.001210526667     0.001247855    0.0016305425      0.00201323    0.0016305425     0.001247855 -0.001210526667  -0.00312008125
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 3: Left Outboard Flap Off -->
          <ifthen>
            <gt><property>damage/left-outboard-flap-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-outboard-flap-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5    -0.001906245   -0.0015646275     -0.00122301     -0.00159116     -0.00195931    -0.001728525     -0.00149774   -0.0016214475    -0.001745155
                        -2    -0.003175158     -0.00283433     -0.00156343     -0.00176221     -0.00196099    -0.001780975     -0.00160096    -0.002041102    -0.002131618
                         0      -0.0040211     -0.00368343      -0.0024943     -0.00263344     -0.00259122      -0.0024934     -0.00237847     -0.00243151     -0.00238926
                         2   -0.0048616275    -0.004591315     -0.00341728    -0.003612415     -0.00380755     -0.00351835     -0.00322915   -0.0033585925    -0.003105665
                         4    -0.005702155      -0.0054992     -0.00496331     -0.00525363     -0.00554395    -0.005306315     -0.00506868    -0.004285675     -0.00382207
                         6   -0.0065426825    -0.006407085     -0.00660263     -0.00687382     -0.00714501    -0.006876075     -0.00660714   -0.0052127575    -0.004538475
                         8     -0.00738321     -0.00731497     -0.00767622     -0.00741296     -0.00809442     -0.00786134     -0.00780169     -0.00613984     -0.00525488
                        10 -0.004872896667 -0.005456456667     -0.00759012     -0.00852285     -0.00945558     -0.00830469      -0.0071538 -0.005021743333     -0.00529101
                        12 -0.002362583333 -0.003597943333     -0.00178072     0.000267075      0.00231487      0.00302835      0.00374183 -0.003903646667     -0.00532714
                        14      0.00014773     -0.00173943     -0.00364977     -0.00369964     -0.00372566     -0.00233075      -0.0043676     -0.00278555     -0.00536327
                        16     -0.00058846     -0.00123297     -0.00333333     -0.00308238     -0.00283143     -0.00279702     -0.00276261 -0.003998826667   -0.0052443475
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 4: Left Wingtip(25%) Off -->
          <ifthen>
            <gt><property>damage/left-wingtip-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-wingtip-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5     -0.00253837    -0.002739555     -0.00294074    -0.001371095      0.00019855    -0.000741525      -0.0016816    -0.001461645     -0.00124169
                        -2    -0.002428708    -0.002611796     -0.00130743    -0.000264235      0.00077896    -0.000268175     -0.00131531    -0.002178532     -0.00211559
                         0      -0.0023556      -0.0024663     -0.00153371     -0.00182214     -0.00039663     -0.00187149     -0.00130296     -0.00213308     -0.00269819
                         2    -0.004688335   -0.0046951975     -0.00190472     -0.00088008      0.00014456    -0.000619195     -0.00138295    -0.003864265     -0.00415649
                         4     -0.00702107    -0.006924095     -0.00411552     -0.00317837     -0.00224122    -0.002906545     -0.00357187     -0.00559545     -0.00561479
                         6    -0.009353805   -0.0091529925     -0.00740294    -0.006170755     -0.00493857     -0.00572988     -0.00652119    -0.007326635     -0.00707309
                         8     -0.01168654     -0.01138189     -0.01096543     -0.01100598     -0.01011352     -0.01064227     -0.01020361     -0.00905782     -0.00853139
                        10 -0.009871523333 -0.009503906667     -0.01320633    -0.012294605     -0.01138288     -0.01157734      -0.0117718 -0.007104976667 -0.007187733333
                        12 -0.008056506667 -0.007625923333      -0.0031559    -0.002717475     -0.00227905     0.000288535      0.00285612 -0.005152133333 -0.005844076667
                        14     -0.00624149     -0.00574794     -0.00436651     -0.00444466     -0.00230839     -0.00245566     -0.00196988     -0.00319929     -0.00450042
                        16     -0.00506567 -0.004368513333     -0.00356785     -0.00196319     -0.00035853    -0.000582715      -0.0008069     -0.00344374     -0.00437252
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 5: Left Elevator Off -->
          <ifthen>
            <gt><property>damage/left-elevator-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-elevator-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5      -0.0046714     -0.00462183     -0.00457226     -0.00309477     -0.00161728    -0.002859085     -0.00410089   -0.0037768175    -0.003452745
                        -2    -0.004671328    -0.004704236     -0.00358093    -0.002248025     -0.00091512     -0.00182989     -0.00274466    -0.004178384    -0.003882492
                         0     -0.00467128      -0.0050341     -0.00393612     -0.00418707     -0.00263476     -0.00415131     -0.00348251     -0.00435216     -0.00416899
                         2     -0.00484105   -0.0051289875     -0.00353841    -0.002349305      -0.0011602     -0.00195294     -0.00274568   -0.0046255625   -0.0043244225
                         4     -0.00501082    -0.005223875     -0.00365678    -0.002644505     -0.00163223    -0.002490065      -0.0033479    -0.004898965    -0.004479855
                         6     -0.00518059   -0.0053187625     -0.00407634      -0.0028704     -0.00166446     -0.00261482     -0.00356518   -0.0051723675   -0.0046352875
                         8     -0.00535036     -0.00541365     -0.00411379      -0.0024112      0.00013569     -0.00253679     -0.00404836     -0.00544577     -0.00479072
                        10     -0.00416758     -0.00522864     -0.00838271    -0.025443585     -0.04250446     -0.02509571     -0.00768696     -0.00483294     -0.00412963
                        12      -0.0029848     -0.00504363     -0.00303016    -0.042868166  -0.06949691667    -0.040662164      0.00130722     -0.00422011     -0.00346854
                        14     -0.00180202     -0.00485862     -0.00508836     -0.00640735     -0.00661759      -0.0040521     -0.00228931     -0.00360728     -0.00280745
                        16  -0.00204394375     -0.00290192     -0.00204461     -0.00096702      0.00011057     -0.00069009     -0.00149075 -0.002972073333   -0.0029370525
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 6: Left Stabilizer Off -->
          <ifthen>
            <gt><property>damage/left-stabilizer-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-stabilizer-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5    -0.008119945   -0.0078778175     -0.00763569     -0.00616733     -0.00469897     -0.00550843     -0.00631789     -0.00641461     -0.00651133
                        -2     -0.00651862    -0.006289666     -0.00433545    -0.002901925      -0.0014684    -0.002226295     -0.00298419     -0.00559991    -0.005943076
                         0     -0.00545107     -0.00527481     -0.00395449     -0.00440364     -0.00260506      -0.0040111       -0.003188     -0.00423529     -0.00556424
                         2   -0.0051665975    -0.004955295     -0.00256033     -0.00152596     -0.00049159     -0.00112253     -0.00175347   -0.0043838575   -0.0054643975
                         4    -0.004882125     -0.00463578     -0.00262192     -0.00174872     -0.00087552    -0.001640245     -0.00240497    -0.004532425    -0.005364555
                         6   -0.0045976525    -0.004316265     -0.00289907    -0.002047425     -0.00119578     -0.00202895     -0.00286212   -0.0046809925   -0.0052647125
                         8     -0.00431318     -0.00399675     -0.00330826     -0.00399644     -0.00289292     -0.00441707     -0.00393921     -0.00482956     -0.00516487
                        10 -0.004122193333 -0.004624363333     -0.00528766    -0.004958765     -0.00462987    -0.004839755     -0.00504964 -0.004317503333 -0.005050576667
                        12 -0.003931206667 -0.005251976667     -0.00077656     -0.00022283       0.0003309     0.002552775      0.00477465 -0.003805446667 -0.004936283333
                        14     -0.00374022     -0.00587959     -0.00378163     -0.00488728     -0.00200661     -0.00348827     -0.00204169     -0.00329339     -0.00482199
                        16  -0.00318423125 -0.004561433333     -0.00445242    -0.003135015     -0.00181761    -0.002652015     -0.00348642 -0.004866043333  -0.00569263875
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
        </sum>
        <value>0</value>
      </ifthen>
    </function>
    <function name="aero/coefficient/CY_damage">
      <description>CY increment of the active damage case: per case, its table over the case's alpha x beta grid times its state</description>
      <ifthen>
        <gt><property>damage/state</property><value>0</value></gt>
        <sum>
          <value>0</value>
          <!-- case 1: Rudder Off -->
          <ifthen>
            <gt><property>damage/rudder-loss</property><value>0</value></gt>
            <product>
              <property>damage/rudder-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5     -0.03259933   -0.0200771375    -0.007554945   -0.0037774725               0    0.0037774725     0.007554945    0.0200771375      0.03259933
                        -2    -0.033473494    -0.019882326     -0.00768786     -0.00384393               0      0.00384393      0.00768786     0.019882326     0.033473494
                         0     -0.03405627      -0.0161892    -0.006670585    -0.003441505               0     0.003441505     0.006670585       0.0161892      0.03405627
                         2     -0.03393107  -0.01625264375      -0.0054608      -0.0027304               0       0.0027304       0.0054608   0.01625264375      0.03393107
                         4     -0.03380587   -0.0163160875    -0.004341015   -0.0021705075               0    0.0021705075     0.004341015    0.0163160875      0.03380587
                         6     -0.03368067  -0.01637953125    -0.004720235   -0.0023601175               0    0.0023601175     0.004720235   0.01637953125      0.03368067
                         8     -0.03355547    -0.016442975     -0.00689868     -0.00288139               0      0.00288139      0.00689868     0.016442975      0.03355547
                        10     -0.03059172  -0.01598870667     -0.00861073    -0.004305365               0     0.004305365      0.00861073   0.01598870667      0.03059172
                        12     -0.02762797  -0.01553443833     -0.00902687    -0.004513435               0     0.004513435      0.00902687   0.01553443833      0.02762797
                        14     -0.02466422     -0.01508017      -0.0071821    -0.002870285               0     0.002870285       0.0071821      0.01508017      0.02466422
                        16    -0.022852815  -0.01509827167     -0.00761429    -0.003807145               0     0.003807145      0.00761429   0.01509827167     0.022852815
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 2: Vertical Tail Off -->
          <ifthen>
            <gt><property>damage/vertical-tail-loss</property><value>0</value></gt>
            <product>
              <property>damage/vertical-tail-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5     -0.12051056     -0.08336176     -0.04621296     -0.02310648               0      0.02310648      0.04621296      0.08336176      0.12051056
                        -2    -0.130483541    -0.091804305     -0.04619193    -0.023095965               0     0.023095965      0.04619193     0.091804305     0.130483541
                         0    -0.137132195    -0.092331215     -0.04609825     -0.02300567               0      0.02300567      0.04609825     0.092331215     0.137132195
                         2   -0.1370662275     -0.09202658    -0.044333225   -0.0221666125               0    0.0221666125     0.044333225      0.09202658    0.1370662275
                         4     -0.13700026    -0.091721945    -0.042852815   -0.0214264075               0    0.0214264075     0.042852815     0.091721945      0.13700026
                         6   -0.1369342925     -0.09141731    -0.042380685   -0.0211903425               0    0.0211903425     0.042380685      0.09141731    0.1369342925
                         8    -0.136868325    -0.091112675    -0.042481165     -0.02210301               0      0.02210301     0.042481165     0.091112675     0.136868325
                        10     -0.13055442    -0.086218725    -0.041989665   -0.0209948325               0    0.0209948325     0.041989665     0.086218725      0.13055442
                        12    -0.124240515    -0.081324775      -0.0424308      -0.0212154               0       0.0212154       0.0424308     0.081324775     0.124240515
                        14     -0.11792661    -0.076430825    -0.040162625     -0.02140167               0      0.02140167     0.040162625     0.076430825      0.11792661
                        16    -0.102130325  -0.07210760667     -0.03440886     -0.01720443               0      0.01720443      0.03440886   0.07210760667     0.102130325
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 3: Left Outboard Flap Off -->
          <ifthen>
            <gt><property>damage/left-outboard-flap-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-outboard-flap-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5    -0.001114615   -0.0016267925     -0.00213897     -0.00111477      -9.057e-05    -0.000708605     -0.00132664   -0.0014308325    -0.001535025
                        -2    -0.001004248     -0.00129963     -0.00185913    -0.001224235     -0.00058934    -0.001397015     -0.00220469     -0.00212961    -0.002264466
                         0     -0.00093067     -0.00035887     -0.00118645     -0.00172081     -0.00160473     -0.00230851     -0.00253328     -0.00249325     -0.00275076
                         2   -0.0013840175     -0.00055323     -0.00124484     -0.00141261     -0.00158038    -0.002380225     -0.00318007   -0.0028290125   -0.0030851675
                         4    -0.001837365     -0.00074759     -0.00198835     -0.00183318     -0.00167801     -0.00258448     -0.00349095    -0.003164775    -0.003419575
                         6   -0.0022907125     -0.00094195     -0.00193205    -0.002014285     -0.00209652    -0.002855185     -0.00361385   -0.0035005375   -0.0037539825
                         8     -0.00274406     -0.00113631     -0.00237307     -0.00176745     -0.00181615     -0.00266923     -0.00345225      -0.0038363     -0.00408839
                        10     -0.00312727 -0.001837136667     -0.00428147     -0.00363188     -0.00298229    -0.004235745      -0.0054892 -0.004821856667     -0.00360939
                        12     -0.00351048 -0.002537963333     -0.00409384     -0.00413247      -0.0041711    -0.003755095     -0.00333909 -0.005807413333     -0.00313039
                        14     -0.00389369     -0.00323879     -0.00530946     -0.00462432     -0.00329425     -0.00492811     -0.00499333     -0.00679297     -0.00265139
                        16   -0.0057767475 -0.004939796667     -0.00593509     -0.00456732     -0.00319955     -0.00400579     -0.00481203 -0.004641886667   -0.0030349775
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 4: Left Wingtip(25%) Off -->
          <ifthen>
            <gt><property>damage/left-wingtip-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-wingtip-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5     0.000968915    0.0014306075       0.0018923      0.00335101      0.00480972     0.004022705      0.00323569    0.0023797175     0.001523745
                        -2    -0.002260654    -0.001734146      -0.0004142     0.001114705      0.00264361     0.002264835      0.00188606     0.000653482      9.4116e-05
                         0      -0.0044137     -0.00362793     -0.00243453     -0.00256826     -0.00090005     -0.00234971     -0.00122629     -0.00148603     -0.00085897
                         2     -0.00514727     -0.00437504     -0.00339005    -0.002307875      -0.0012257    -0.001638885     -0.00205207    -0.003201995     -0.00241077
                         4     -0.00588084     -0.00512215     -0.00478407     -0.00368809     -0.00259211    -0.003090065     -0.00358802     -0.00491796     -0.00396257
                         6     -0.00661441     -0.00586926     -0.00595842    -0.004874235     -0.00379005    -0.004360255     -0.00493046    -0.006633925     -0.00551437
                         8     -0.00734798     -0.00661637     -0.00724483     -0.00799401     -0.00633964     -0.00866314     -0.00712601     -0.00834989     -0.00706617
                        10 -0.008355223333       -0.007289     -0.00902112     -0.00793537     -0.00684962     -0.00810003     -0.00935044      -0.0097615 -0.008157843333
                        12 -0.009362466667     -0.00796163     -0.00960438     -0.00861224      -0.0076201      -0.0082859      -0.0089517     -0.01117311 -0.009249516667
                        14     -0.01036971     -0.00863426     -0.00960144     -0.01073615     -0.00896938     -0.01152875     -0.01150362     -0.01258472     -0.01034119
                        16  -0.01066543375 -0.009775343333     -0.00933928    -0.007778185     -0.00621709     -0.00784595     -0.00947481  -0.01012931667     -0.00941245
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 5: Left Elevator Off -->
          <ifthen>
            <gt><property>damage/left-elevator-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-elevator-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5      0.00064551     0.001152175      0.00165884      0.00252137       0.0033839      0.00298638      0.00258886    0.0016978575     0.000806855
                        -2    -0.000366756     0.000351516      0.00177166      0.00270707      0.00364248     0.003160305      0.00267813      0.00162941     0.000975596
                         0      -0.0010416       0.0005231      0.00182765       0.0011292      0.00213491      0.00122944      0.00193175      0.00079315      0.00108809
                         2   -0.0007952775    0.0005860425       0.0018842     0.002284795      0.00268539     0.002501715      0.00231804     0.000770065      0.00136266
                         4    -0.000548955     0.000648985      0.00151629      0.00216297      0.00280965      0.00240484      0.00200003      0.00074698      0.00163723
                         6   -0.0003026325    0.0007119275      0.00117555      0.00186805      0.00256055     0.002160855      0.00176116     0.000723895       0.0019118
                         8      -5.631e-05      0.00077487      0.00121154      0.00096053      0.00198321      0.00032645      0.00132706      0.00070081      0.00218637
                        10       0.0003318      0.00080902      0.00130291     0.001203295      0.00110368     0.001139865      0.00117605      0.00066476  0.002356783333
                        12      0.00071991      0.00084317      0.00159174     0.001973738  0.002369986667     0.002584832      0.00345543      0.00062871  0.002527196667
                        14      0.00110802      0.00087732      0.00120225      0.00165969      0.00208444      0.00098778      0.00181331      0.00059266      0.00269761
                        16   -0.0004661075 0.0002491033333      -0.0012898      0.00107677      0.00344334     0.003061515      0.00267969      0.00140209   0.00328100125
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 6: Left Stabilizer Off -->
          <ifthen>
            <gt><property>damage/left-stabilizer-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-stabilizer-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5    -0.008478955   -0.0085761175     -0.00867328    -0.007305095     -0.00593691     -0.00569992     -0.00546293    -0.002725835       1.126e-05
                        -2    -0.008206636    -0.008355018     -0.00733599    -0.006214765     -0.00509354    -0.004765575     -0.00443761    -0.001681908     0.001924594
                         0     -0.00802509     -0.00837835     -0.00654356     -0.00764472     -0.00601693     -0.00621869     -0.00434398     -0.00388398      0.00320015
                         2   -0.0076246775   -0.0075021325     -0.00576944    -0.004815515     -0.00386159    -0.003476205     -0.00309082     -0.00321334    0.0030521575
                         4    -0.007224265    -0.006625915     -0.00476093    -0.003859335     -0.00295774    -0.002695285     -0.00243283      -0.0025427     0.002904165
                         6   -0.0068238525   -0.0057496975     -0.00388989    -0.002790215     -0.00169054    -0.001713795     -0.00173705     -0.00187206    0.0027561725
                         8     -0.00642344     -0.00487348     -0.00374425     -0.00425698     -0.00233721     -0.00363348     -0.00186094     -0.00120142      0.00260818
                        10 -0.003646806667 -0.002837293333     -0.00258543     -0.00128447       1.649e-05     -0.00043223     -0.00088095 -0.001188753333  0.003081233333
                        12 -0.0008701733333 -0.0008011066667     -0.00083753     0.000663925      0.00216538      0.00189432      0.00162326 -0.001176086667  0.003554286667
                        14      0.00190646      0.00123508      0.00020785      0.00019058      0.00163999     -0.00048704     -0.00104523     -0.00116342      0.00402734
                        16      0.00173639      0.00266799      0.00306664      0.00432937       0.0055921      0.00485619      0.00412028  0.002989853333      0.00494956
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
        </sum>
        <value>0</value>
      </ifthen>
    </function>
    <function name="aero/coefficient/CZ_damage">
      <description>CZ increment of the active damage case: per case, its table over the case's alpha x beta grid times its state</description>
      <ifthen>
        <gt><property>damage/state</property><value>0</value></gt>
        <sum>
          <value>0</value>
          <!-- case 1: Rudder Off -->
          <ifthen>
            <gt><property>damage/rudder-loss</property><value>0</value></gt>
            <product>
              <property>damage/rudder-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5    -0.003295025     -0.00236439    -0.001433755    0.0017668175      0.00496739    0.0017668175    -0.001433755     -0.00236439    -0.003295025
                        -2    -0.004545059    -0.004232591    -0.002058175    0.0012435625       0.0045453    0.0012435625    -0.002058175    -0.004232591    -0.004545059
                         0    -0.005378415    -0.007538615     -0.00384019    -0.006488625     -0.00095745    -0.006488625     -0.00384019    -0.007538615    -0.005378415
                         2  -0.00485716125  -0.00683103625     -0.00046865      0.00386534      0.00819933      0.00386534     -0.00046865  -0.00683103625  -0.00485716125
                         4   -0.0043359075   -0.0061234575     0.000282375    0.0037720575      0.00726174    0.0037720575     0.000282375   -0.0061234575   -0.0043359075
                         6  -0.00381465375  -0.00541587875      6.1845e-05    0.0032419125      0.00642198    0.0032419125      6.1845e-05  -0.00541587875  -0.00381465375
                         8      -0.0032934      -0.0047083     -0.00400191    -0.005922805     -0.00095048    -0.005922805     -0.00400191      -0.0047083      -0.0032934
                        10 -0.005146068333 -0.004114293333     0.006682485    0.0100134625      0.01334444    0.0100134625     0.006682485 -0.004114293333 -0.005146068333
                        12 -0.006998736667 -0.003520286667    -0.001472985    0.0050221075       0.0115172    0.0050221075    -0.001472985 -0.003520286667 -0.006998736667
                        14    -0.008851405     -0.00292628     -0.00217561     -0.00683534     -0.00168072     -0.00683534     -0.00217561     -0.00292628    -0.008851405
                        16  -0.00807994375     -0.00591645     -0.00392207    -0.001076335       0.0017694    -0.001076335     -0.00392207     -0.00591645  -0.00807994375
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 2: Vertical Tail Off -->
          <ifthen>
            <gt><property>damage/vertical-tail-loss</property><value>0</value></gt>
            <product>
              <property>damage/vertical-tail-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5     0.007790245    0.0085999125      0.00940958      0.00839011      0.00737064      0.00839011      0.00940958    0.0085999125     0.007790245
                        -2     0.009080734     0.009962752      0.01040644      0.00896424      0.00752204      0.00896424      0.01040644     0.009962752     0.009080734
                         0      0.00994106      0.01111248       0.0095002      0.00867189      0.00804124      0.00867189       0.0095002      0.01111248      0.00994106
                         2    0.0119919675   0.01235005375        0.008924     0.007704385      0.00648477     0.007704385        0.008924   0.01235005375    0.0119919675
                         4     0.014042875    0.0135876275      0.01027678      0.00808011      0.00588344      0.00808011      0.01027678    0.0135876275     0.014042875
                         6    0.0160937825   0.01482520125      0.01035891     0.008221095      0.00608328     0.008221095      0.01035891   0.01482520125    0.0160937825
                         8      0.01814469     0.016062775     0.011135975     0.009046155      0.00621671     0.009046155     0.011135975     0.016062775      0.01814469
                        10   0.01742761333       0.0159832       0.0107474     0.008682095      0.00661679     0.008682095       0.0107474       0.0159832   0.01742761333
                        12   0.01671053667     0.015903625      0.00980465     0.008247775       0.0066909     0.008247775      0.00980465     0.015903625   0.01671053667
                        14      0.01599346      0.01582405     0.013807915     0.012549735      0.00789506     0.012549735     0.013807915      0.01582405      0.01599346
                        16   0.01557248438     0.013671485      0.00897283     0.006294255      0.00361568     0.006294255      0.00897283     0.013671485   0.01557248438
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 3: Left Outboard Flap Off -->
          <ifthen>
            <gt><property>damage/left-outboard-flap-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-outboard-flap-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5      0.02433395       0.0249567      0.02557945      0.02508548      0.02459151      0.02128432      0.01797713     0.013185305      0.00839348
                        -2      0.03334265     0.033995766      0.03473993     0.035504995      0.03627006      0.03420236      0.03213466     0.025316902     0.020889716
                         0      0.03934845      0.04012303      0.04161068      0.04011442      0.04151177      0.03814467      0.03709805      0.03218917      0.02922054
                         2     0.043042525    0.0450802275      0.04923259       0.0510847      0.05293681      0.04972285      0.04650889      0.03839641      0.03481003
                         4       0.0467366     0.050037425      0.05799902     0.059389725      0.06078043     0.057600755      0.05442108      0.04460365      0.04039952
                         6     0.050430675    0.0549946225       0.0622711      0.06410598      0.06594086      0.06411014      0.06227942      0.05081089      0.04598901
                         8      0.05412475      0.05995182      0.06408762      0.06398275      0.06612293      0.06498214      0.06327198      0.05701813       0.0515785
                        10   0.04532858667   0.05339852667      0.06771729     0.070426305      0.07313532     0.071868105      0.07060089      0.05913955   0.05846639333
                        12   0.03653242333   0.04684523333       0.0617279      0.06219357      0.06265924      0.05718948      0.05171972      0.06126097   0.06535428667
                        14      0.02773626      0.04029194      0.05715366      0.05717548      0.05878136      0.05558595      0.06331242      0.06338239      0.07224218
                        16    0.0311322275   0.04231221333      0.05216131      0.05384318      0.05552505       0.0604516      0.06537815   0.06837241333   0.07364447375
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 4: Left Wingtip(25%) Off -->
          <ifthen>
            <gt><property>damage/left-wingtip-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-wingtip-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5     -0.03914174     -0.04172982      -0.0443179     -0.04086188     -0.03740586    -0.040235445     -0.04306503     -0.04204215     -0.04101927
                        -2     -0.01546727     -0.01828352     -0.02108899    -0.016974285     -0.01285958    -0.016752615     -0.02064565    -0.025602452    -0.024924594
                         0      0.00031571     -0.00341322     -0.00422482     -0.00856331     -0.00291487     -0.01004855     -0.00778844     -0.01349258     -0.01419481
                         2     0.014851035     0.011619265      0.01592144      0.01910924      0.02229704      0.01784993      0.01340282    0.0010397475   -0.0007011575
                         4      0.02938636      0.02665175      0.03325533     0.036813385      0.04037144     0.036086465      0.03180149     0.015572075     0.012792495
                         6     0.043921685     0.041684235      0.04945806     0.051876385      0.05429471      0.05060189      0.04690907    0.0301044025    0.0262861475
                         8      0.05845701      0.05671672      0.05647968      0.05176481      0.05734324      0.05014773      0.05157369      0.04463673       0.0397798
                        10   0.05497504333   0.05344282333      0.07392445     0.075648375       0.0773723      0.07452557      0.07167884      0.04346575   0.04252529333
                        12   0.05149307667   0.05016892667      0.06004311      0.06264655      0.06524999     0.058830335      0.05241068      0.04229477   0.04527078667
                        14      0.04801111      0.04689503      0.04779255      0.04387032      0.04605746      0.03720433      0.04329194      0.04112379      0.04801628
                        16    0.0475052525      0.04584954      0.05111473      0.05027923      0.04944373     0.046252655      0.04306158   0.04647766333      0.05031688
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 5: Left Elevator Off -->
          <ifthen>
            <gt><property>damage/left-elevator-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-elevator-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5    -0.019149865   -0.0172170825      -0.0152843    -0.009276385     -0.00326847    -0.006409135      -0.0095498     -0.01003345      -0.0105171
                        -2    -0.019010458    -0.017363932     -0.01425424     -0.00776511     -0.00127598     -0.00259659      -0.0039172    -0.011232048     -0.01130742
                         0     -0.01891752     -0.01841602     -0.01360696     -0.01644328     -0.00741052     -0.01151967     -0.00706799     -0.01339204      -0.0118343
                         2   -0.0167970375   -0.0161991975      -0.0098665     -0.00337179      0.00312292     -0.00050216     -0.00412724   -0.0112451625   -0.0096447375
                         4    -0.014676555    -0.013982375     -0.00735361     -0.00159405      0.00416551     0.002002525     -0.00016046    -0.009098285    -0.007455175
                         6   -0.0125560725   -0.0117655525     -0.00346384     0.001623905      0.00671165      0.00482088      0.00293011   -0.0069514075   -0.0052656125
                         8     -0.01043559     -0.00954873     -0.00721196     -0.00703257      0.00143187     -0.00451433      -0.0024437     -0.00480453     -0.00307605
                        10  -0.01030956667 -0.004851313333      0.00441571     -0.01896192     -0.04233955    -0.015178175       0.0119832     -0.00302934 -0.001449626667
                        12  -0.01018354333 -0.0001538966667      0.00251391     -0.03676994  -0.06419260333    -0.039329178     -0.00047593     -0.00125415 0.0001767966667
                        14     -0.01005752      0.00454352      0.00204341      -0.0045638     -0.00826409     -0.01138031     -0.00078926      0.00052104      0.00180322
                        16     -0.00458429      0.00058978     -0.00260907     0.005048495      0.01270606      0.00948927      0.00627248  0.005700513333   0.00464135875
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 6: Left Stabilizer Off -->
          <ifthen>
            <gt><property>damage/left-stabilizer-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-stabilizer-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5    -0.076336085   -0.0726881925      -0.0690403     -0.06213194     -0.05522358     -0.05512251     -0.05502144    -0.039737225     -0.02445301
                        -2     -0.06417419    -0.060410754     -0.05185932     -0.04464905     -0.03743878     -0.03677253     -0.03610628    -0.033648014    -0.018089596
                         0     -0.05606626     -0.05184065     -0.04318519     -0.04421675     -0.03430207     -0.03869305     -0.03033583     -0.03050255     -0.01384732
                         2    -0.044877055    -0.040869465     -0.02885602     -0.02163966      -0.0144233     -0.01581191     -0.01720052     -0.02083059     -0.00575239
                         4     -0.03368785     -0.02989828     -0.01630481     -0.01022727     -0.00414973     -0.00507208     -0.00599443     -0.01115863      0.00234254
                         6    -0.022498645    -0.018927095      -0.0052313    -0.000512195      0.00420691      0.00490209      0.00559727     -0.00148667      0.01043747
                         8     -0.01130944     -0.00795591     -0.00124326     -0.00339139      0.00321673      0.00055179      0.00647835      0.00818529       0.0185324
                        10  0.001809536667      0.00598381      0.01401768     0.017773585      0.02152949     0.022221535      0.02291358   0.01112421667      0.02299425
                        12   0.01492851333      0.01992353      0.01589927      0.01877222      0.02164517     0.016144385       0.0106436   0.01406314333       0.0274561
                        14      0.02804749      0.03386325      0.02336788      0.01824384      0.01885545       0.0123395      0.01671469      0.01700207      0.03191795
                        16   0.04356206875   0.04733940333        0.047241      0.04197153      0.03670206     0.038282885      0.03986371   0.04125165667      0.04293129
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
        </sum>
        <value>0</value>
      </ifthen>
    </function>
    <function name="aero/coefficient/Cl_damage">
      <description>Cl increment of the active damage case: per case, its table over the case's alpha x beta grid times its state</description>
      <ifthen>
        <gt><property>damage/state</property><value>0</value></gt>
        <sum>
          <value>0</value>
          <!-- case 1: Rudder Off -->
          <ifthen>
            <gt><property>damage/rudder-loss</property><value>0</value></gt>
            <product>
              <property>damage/rudder-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5    -0.003389655    -0.002238855    -0.001088055   -0.0005440275               0    0.0005440275     0.001088055     0.002238855     0.003389655
                        -2    -0.003876603    -0.002507479    -0.000784525   -0.0003922625               0    0.0003922625     0.000784525     0.002507479     0.003876603
                         0    -0.004201235    -0.001958815     -0.00072973    -0.000309795               0     0.000309795      0.00072973     0.001958815     0.004201235
                         2    -0.004148625    -0.001977865       -0.000636       -0.000318               0        0.000318        0.000636     0.001977865     0.004148625
                         4    -0.004096015    -0.001996915    -0.000587255   -0.0002936275               0    0.0002936275     0.000587255     0.001996915     0.004096015
                         6    -0.004043405    -0.002015965    -0.000583195   -0.0002915975               0    0.0002915975     0.000583195     0.002015965     0.004043405
                         8    -0.003990795    -0.002035015    -0.000583885     -0.00029506               0      0.00029506     0.000583885     0.002035015     0.003990795
                        10 -0.003342006667 -0.002427483333     -0.00103788     -0.00051894               0      0.00051894      0.00103788  0.002427483333  0.003342006667
                        12 -0.002693218333 -0.002819951667     -0.00010057     -5.0285e-05               0      5.0285e-05      0.00010057  0.002819951667  0.002693218333
                        14     -0.00204443     -0.00321242     -0.00151064    -0.000647585               0     0.000647585      0.00151064      0.00321242      0.00204443
                        16  -0.00206318625     -0.00177318    -0.000637005   -0.0003185025               0    0.0003185025     0.000637005      0.00177318   0.00206318625
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 2: Vertical Tail Off -->
          <ifthen>
            <gt><property>damage/vertical-tail-loss</property><value>0</value></gt>
            <product>
              <property>damage/vertical-tail-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5   -0.0108430875  -0.00798607375     -0.00512906     -0.00256453               0      0.00256453      0.00512906   0.00798607375    0.0108430875
                        -2     -0.01232133    -0.009251352     -0.00472952     -0.00236476               0      0.00236476      0.00472952     0.009251352      0.01232133
                         0    -0.013306825     -0.00938499     -0.00462891    -0.002276165               0     0.002276165      0.00462891      0.00938499     0.013306825
                         2  -0.01322264125    -0.009351925    -0.004359125   -0.0021795625               0    0.0021795625     0.004359125     0.009351925   0.01322264125
                         4   -0.0131384575     -0.00931886    -0.004186115   -0.0020930575               0    0.0020930575     0.004186115      0.00931886    0.0131384575
                         6  -0.01305427375    -0.009285795     -0.00421906     -0.00210953               0      0.00210953      0.00421906     0.009285795   0.01305427375
                         8     -0.01297009     -0.00925273    -0.004209805     -0.00218128               0      0.00218128     0.004209805      0.00925273      0.01297009
                        10  -0.01290649833 -0.009052848333     -0.00455649    -0.002278245               0     0.002278245      0.00455649  0.009052848333   0.01290649833
                        12  -0.01284290667 -0.008852966667     -0.00381504     -0.00190752               0      0.00190752      0.00381504  0.008852966667   0.01284290667
                        14    -0.012779315    -0.008653085     -0.00507833      -0.0023308               0       0.0023308      0.00507833     0.008653085     0.012779315
                        16   -0.0112081325 -0.008127748333    -0.003902145   -0.0019510725               0    0.0019510725     0.003902145  0.008127748333    0.0112081325
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 3: Left Outboard Flap Off -->
          <ifthen>
            <gt><property>damage/left-outboard-flap-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-outboard-flap-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5     -0.00616967    -0.005934165     -0.00569866     -0.00519933         -0.0047     -0.00415279     -0.00360558     -0.00270514      -0.0018047
                        -2    -0.008312024    -0.008091428     -0.00795298    -0.007747605     -0.00754223     -0.00725243     -0.00696263    -0.005899816    -0.005048954
                         0     -0.00974026      -0.0095793     -0.00953901     -0.00928177      -0.0091113     -0.00874699     -0.00845909     -0.00786434     -0.00721179
                         2   -0.0108494575     -0.01074328     -0.01100905     -0.01096023     -0.01091141    -0.010518555      -0.0101257   -0.0092048875   -0.0085474575
                         4    -0.011958655     -0.01190726      -0.0126021     -0.01255696     -0.01251182    -0.012169295     -0.01182677    -0.010545435    -0.009883125
                         6   -0.0130678525     -0.01307124     -0.01371342    -0.013662935     -0.01361245     -0.01331493     -0.01301741   -0.0118859825   -0.0112187925
                         8     -0.01417705     -0.01423522     -0.01457372      -0.0147114      -0.0145428     -0.01438477     -0.01412037     -0.01322653     -0.01255446
                        10     -0.01201376     -0.01316056     -0.01425633    -0.014432085     -0.01460784     -0.01414836     -0.01368888  -0.01338897333     -0.01302855
                        12     -0.00985047      -0.0120859     -0.01482901     -0.01369314     -0.01255727    -0.014136285      -0.0157153  -0.01355141667     -0.01350264
                        14     -0.00768718     -0.01101124     -0.01312932     -0.01332206      -0.0135422     -0.01321792      -0.0133861     -0.01371386     -0.01397673
                        16  -0.00841121625  -0.01047582333     -0.01291708    -0.012892405     -0.01286773       -0.013072     -0.01327627  -0.01360777333    -0.014092965
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 4: Left Wingtip(25%) Off -->
          <ifthen>
            <gt><property>damage/left-wingtip-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-wingtip-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5      0.01203143       0.0130915      0.01415157     0.014436725      0.01472188      0.01466738      0.01461288    0.0136459025     0.012678925
                        -2     0.003754742      0.00476745      0.00568751      0.00610224      0.00651697      0.00684982      0.00718267     0.007392218      0.00672238
                         0     -0.00176305     -0.00093979     -0.00010397      0.00042393       0.0006997      0.00123665       0.0015514      0.00223263      0.00275135
                         2     -0.00694985     -0.00624153     -0.00600734     -0.00566547      -0.0053236      -0.0048666      -0.0044096   -0.0030348975   -0.0023325975
                         4     -0.01213665     -0.01154327     -0.01173445      -0.0113938     -0.01105315     -0.01057941     -0.01010567    -0.008302425    -0.007416545
                         6     -0.01732345     -0.01684501     -0.01692713      -0.0166417     -0.01635627     -0.01588097     -0.01540567   -0.0135699525   -0.0125004925
                         8     -0.02251025     -0.02214675     -0.02143871     -0.02122904     -0.02073278     -0.02040263     -0.01982602     -0.01883748     -0.01758444
                        10  -0.02166732333     -0.02143822     -0.02467341     -0.02441333     -0.02415325    -0.023380225      -0.0226072  -0.01873483333  -0.01808404667
                        12  -0.02082439667     -0.02072969     -0.02259742    -0.022041085     -0.02148475     -0.02285674     -0.02422873  -0.01863218667  -0.01858365333
                        14     -0.01998147     -0.02002116     -0.01880957     -0.01811439     -0.01806409     -0.01781857     -0.01812188     -0.01852954     -0.01908326
                        16   -0.0203983425  -0.01955727333     -0.01829976    -0.017617185     -0.01693461     -0.01710311     -0.01727161      -0.0186057  -0.01928555375
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 5: Left Elevator Off -->
          <ifthen>
            <gt><property>damage/left-elevator-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-elevator-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5      0.00049251     0.000391455       0.0002904     0.000134635      -2.113e-05     0.000279535       0.0005802      0.00036957      0.00015894
                        -2      0.00032379     0.000269244      0.00021031      5.8635e-05      -9.304e-05     -5.6075e-05      -1.911e-05     0.000237882      5.5728e-05
                         0      0.00021131       0.0003428       0.0001956      0.00028227      -9.309e-05       9.903e-05        2.59e-06       5.517e-05      -1.308e-05
                         2     0.000119395    0.0002182775       2.606e-05    -0.000133935     -0.00029393    -0.000204695     -0.00011546       1.918e-05      -3.232e-05
                         4       2.748e-05      9.3755e-05      -9.738e-05     -0.00025981     -0.00042224     -0.00032613     -0.00023002      -1.681e-05      -5.156e-05
                         6     -6.4435e-05    -3.07675e-05     -0.00015759     -0.00022128     -0.00028497    -0.000242095     -0.00019922       -5.28e-05       -7.08e-05
                         8     -0.00015635     -0.00015529     -0.00017235     -0.00013734      -0.0002625     -0.00023769     -0.00023206      -8.879e-05      -9.004e-05
                        10 0.0004952233333     -0.00095008       3.521e-05     0.000425315      0.00081542      0.00063961       0.0004638 -9.456333333e-05 -0.0001036166667
                        12  0.001146796667     -0.00174487     -0.00169555     -0.00038139 0.0006345066667    -0.000528062     -0.00252572 -0.0001003366667 -0.0001171933333
                        14      0.00179837     -0.00253966     -0.00076727     -0.00039247        2.69e-05      0.00053451      0.00044195     -0.00010611     -0.00013077
                        16   0.00078549875     -0.00038054     -0.00058893     -0.00036916     -0.00014939     -8.5175e-05      -2.096e-05     -0.00031953     -0.00047468
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 6: Left Stabilizer Off -->
          <ifthen>
            <gt><property>damage/left-stabilizer-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-stabilizer-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5     0.003001725    0.0025690575      0.00213639      0.00205664      0.00197689      0.00226435      0.00255181      0.00230629      0.00206077
                        -2     0.002065746     0.001623088      0.00118869     0.001076895       0.0009651      0.00094001      0.00091492     0.001833464      0.00179095
                         0      0.00144176      0.00095914      0.00064476      0.00068168      0.00039673      0.00059198      0.00054234      0.00084156      0.00161107
                         2    0.0006932825     0.000347755      -5.719e-05    -0.000169705     -0.00028222     -0.00014363       -5.04e-06    0.0003274225    0.0009459825
                         4     -5.5195e-05     -0.00026363     -0.00075813     -0.00082532     -0.00089251    -0.000740765     -0.00058902    -0.000186715     0.000280895
                         6   -0.0008036725    -0.000875015     -0.00135036    -0.001306345     -0.00126233    -0.001165505     -0.00106868   -0.0007008525   -0.0003841925
                         8     -0.00155215      -0.0014864     -0.00166068     -0.00146454     -0.00158478      -0.0014632     -0.00156967     -0.00121499     -0.00104928
                        10     -0.00145585 -0.002818546667     -0.00207532     -0.00199621      -0.0019171     -0.00162118     -0.00132526     -0.00139533     -0.00146781
                        12     -0.00135955 -0.004150693333      -0.0033395    -0.002595225     -0.00185095     -0.00297366     -0.00409637     -0.00157567     -0.00188634
                        14     -0.00126325     -0.00548284     -0.00354086     -0.00251296     -0.00226266     -0.00163204       -0.001804     -0.00175601     -0.00230487
                        16  -0.00277116375     -0.00406566     -0.00407568    -0.003637845     -0.00320001     -0.00302665     -0.00285329     -0.00309576  -0.00292788375
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
        </sum>
        <value>0</value>
      </ifthen>
    </function>
    <function name="aero/coefficient/Cm_damage">
      <description>Cm increment of the active damage case: per case, its table over the case's alpha x beta grid times its state</description>
      <ifthen>
        <gt><property>damage/state</property><value>0</value></gt>
        <sum>
          <value>0</value>
          <!-- case 1: Rudder Off -->
          <ifthen>
            <gt><property>damage/rudder-loss</property><value>0</value></gt>
            <product>
              <property>damage/rudder-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5     0.005942295      0.00430137     0.002660445   -0.0015247625     -0.00570997   -0.0015247625     0.002660445      0.00430137     0.005942295
                        -2      0.00509697     0.003049246     0.002505655   -0.0014103625     -0.00532638   -0.0014103625     0.002505655     0.003049246      0.00509697
                         0      0.00453342       0.0008585     0.003658275      0.00247491     -0.00248639      0.00247491     0.003658275       0.0008585      0.00453342
                         2     0.004479275      0.00074199     0.000317975   -0.0031276525     -0.00657328   -0.0031276525     0.000317975      0.00074199     0.004479275
                         4      0.00442513      0.00062548     -0.00147334    -0.004135175     -0.00679701    -0.004135175     -0.00147334      0.00062548      0.00442513
                         6     0.004370985      0.00050897     -0.00358969    -0.005965655     -0.00834162    -0.005965655     -0.00358969      0.00050897     0.004370985
                         8      0.00431684      0.00039246     -0.00273504     0.001700275     -0.00134853     0.001700275     -0.00273504      0.00039246      0.00431684
                        10  0.002548521667 0.0005491533333    -0.000108645   -0.0006050125     -0.00110138   -0.0006050125    -0.000108645 0.0005491533333  0.002548521667
                        12 0.0007802033333 0.0007058466667     -0.00799448    -0.007087835     -0.00618119    -0.007087835     -0.00799448 0.0007058466667 0.0007802033333
                        14    -0.000988115      0.00086254     -0.00546461     -0.00307758     -0.00609175     -0.00307758     -0.00546461      0.00086254    -0.000988115
                        16 -0.000318064375 8.274833333e-05      -0.0082778     -0.00701628     -0.00575476     -0.00701628      -0.0082778 8.274833333e-05 -0.000318064375
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 2: Vertical Tail Off -->
          <ifthen>
            <gt><property>damage/vertical-tail-loss</property><value>0</value></gt>
            <product>
              <property>damage/vertical-tail-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5    0.0234647975   0.02721548375      0.03096617     0.029126485       0.0272868     0.029126485      0.03096617   0.02721548375    0.0234647975
                        -2     0.028956059     0.034152492     0.031853845    0.0294121175      0.02697039    0.0294121175     0.031853845     0.034152492     0.028956059
                         0       0.0326169      0.04359632     0.031636025     0.031435735      0.02783849     0.031435735     0.031636025      0.04359632       0.0326169
                         2   0.03743888125   0.04457920875     0.027784155    0.0250432125      0.02230227    0.0250432125     0.027784155   0.04457920875   0.03743888125
                         4    0.0422608625    0.0455620975     0.029423575    0.0246307875        0.019838    0.0246307875     0.029423575    0.0455620975    0.0422608625
                         6   0.04708284375   0.04654498625     0.029805975    0.0236341475      0.01746232    0.0236341475     0.029805975   0.04654498625   0.04708284375
                         8     0.051904825     0.047527875      0.02986799      0.02101006      0.01810432      0.02101006      0.02986799     0.047527875     0.051904825
                        10   0.04939802333   0.04354736833       0.0264998     0.020616655      0.01473351     0.020616655       0.0264998   0.04354736833   0.04939802333
                        12   0.04689122167   0.03956686167      0.02634391       0.0191951      0.01204629       0.0191951      0.02634391   0.03956686167   0.04689122167
                        14      0.04438442     0.035586355     0.020644775     0.015263945      0.01579632     0.015263945     0.020644775     0.035586355      0.04438442
                        16    0.0425058625      0.03222401     0.014712695    0.0132100375      0.01170738    0.0132100375     0.014712695      0.03222401    0.0425058625
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 3: Left Outboard Flap Off -->
          <ifthen>
            <gt><property>damage/left-outboard-flap-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-outboard-flap-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5    -0.001797825    0.0052816225      0.01236107     0.012328515      0.01229596      0.01201541      0.01173486    0.0088434375     0.005952015
                        -2    -0.003668694     0.004813028      0.02016698     0.020982075      0.02179717      0.02202931      0.02226145     0.016379794     0.013537884
                         0     -0.00491594      0.00917488      0.02157312      0.02477449      0.02768202      0.02627052      0.02494232      0.02123899      0.01859513
                         2   -0.0059059525    0.0103185225      0.02702889       0.0322167      0.03740451      0.03495958      0.03251465       0.0263241     0.023390555
                         4    -0.006895965     0.011462165      0.03490834      0.04060701      0.04630568       0.0436475      0.04098932      0.03140921      0.02818598
                         6   -0.0078859775    0.0126058075      0.03805464     0.044198375      0.05034211       0.0490421      0.04774209      0.03649432     0.032981405
                         8     -0.00887599      0.01374945      0.03478997      0.04099228      0.04907075      0.05036272      0.04987099      0.04157943      0.03777683
                        10 -0.006309596667  0.003121756667      0.03239934      0.03892458      0.04544982      0.04975402      0.05405822   0.04908662667   0.04264563333
                        12 -0.003743203333 -0.007505936667       0.0331448     0.040972705      0.04880061     0.043365875      0.03793114   0.05659382333   0.04751443667
                        14     -0.00117681     -0.01813363      0.01154171      0.02159137      0.03563416      0.05477734      0.04828375      0.06410102      0.05238324
                        16      0.00424951      0.00262696      0.00851315     0.023178565      0.03784398      0.04140824       0.0449725       0.0510138     0.051204135
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 4: Left Wingtip(25%) Off -->
          <ifthen>
            <gt><property>damage/left-wingtip-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-wingtip-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5    -0.016048895   -0.0216187075     -0.02718852    -0.031215745     -0.03524297    -0.033859895     -0.03247682     -0.03053644     -0.02859606
                        -2      -0.0004559     -0.00559396     -0.01046387    -0.014290145     -0.01811642    -0.016916815     -0.01571721       -0.016196    -0.014936082
                         0      0.00993943      0.00652838       0.0019141      0.00046791     -0.00344271     -0.00151376     -0.00381272      -0.0043675     -0.00582943
                         2      0.02172521     0.017841595      0.01448244     0.010852375      0.00722231     0.007266825      0.00731134      0.00653944      0.00475813
                         4      0.03351099      0.02915481      0.02772046      0.02434356      0.02096666     0.020184055      0.01940145      0.01744638      0.01534569
                         6      0.04529677     0.040468025       0.0368874       0.0336518       0.0304162     0.030073675      0.02973115      0.02835332      0.02593325
                         8      0.05708255      0.05178124        0.045515       0.0445759      0.04147976      0.04098202       0.0397644      0.03926026      0.03652081
                        10      0.04992696   0.04598675667      0.05441854      0.05019341      0.04596828     0.047224885      0.04848149   0.04118883667      0.03769318
                        12      0.04277137   0.04019227333      0.04757041       0.0458649      0.04415939     0.038883275      0.03360716   0.04311741333      0.03886555
                        14      0.03561578      0.03439779      0.03332566      0.02953353      0.03501707      0.04780299      0.04325806      0.04504599      0.04003792
                        16   0.03688758375      0.03687528      0.03464756     0.037200765      0.03975397     0.040823755      0.04189354      0.04141984   0.04158250375
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 5: Left Elevator Off -->
          <ifthen>
            <gt><property>damage/left-elevator-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-elevator-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5    -0.067563585   -0.0645808675     -0.06159815     -0.05728476     -0.05297137    -0.048285915     -0.04360046   -0.0389107725    -0.034221085
                        -2     -0.06234201    -0.058697242     -0.05042888     -0.04768993     -0.04495098    -0.036868435     -0.02878589    -0.034039742    -0.029364106
                         0     -0.05886096     -0.05256799     -0.04626421     -0.04274307     -0.03956233       -0.028864     -0.02595852     -0.03074555     -0.02612612
                         2   -0.0504238175     -0.04483289     -0.04180626    -0.040133775     -0.03846129    -0.033610375     -0.02875946   -0.0232119225   -0.0187617975
                         4    -0.041986675     -0.03709779     -0.03368638     -0.03296031     -0.03223424     -0.02748917      -0.0227441    -0.015678295    -0.011397475
                         6   -0.0335495325     -0.02936269     -0.02667164     -0.02678376     -0.02689588     -0.02062865     -0.01436142   -0.0081446675   -0.0040331525
                         8     -0.02511239     -0.02162759     -0.01917396     -0.01597281     -0.01636754     -0.00828942     -0.00617886     -0.00061104      0.00333117
                        10  -0.01304484667     -0.01267205     -0.01138793     -0.02176251     -0.03213709    -0.014834575      0.00246794  0.007155023333      0.01227763
                        12 -0.0009773033333     -0.00371651     -0.00765787    -0.034988812      -0.0505632     -0.02939746     -0.00760449   0.01492108667      0.02122409
                        14      0.01109024      0.00523903     -0.01064594     -0.01259784     -0.00465912      0.01525216        0.006635      0.02268715      0.03017055
                        16   0.02839753875       0.0286008      0.00594717      0.00710888      0.00827059     0.010353075      0.01243556      0.03644954   0.03932626375
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 6: Left Stabilizer Off -->
          <ifthen>
            <gt><property>damage/left-stabilizer-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-stabilizer-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5    -0.298321225   -0.2891163775     -0.27991153     -0.27175339     -0.26359525    -0.249792065     -0.23598888     -0.17292004      -0.1098512
                        -2    -0.245351506    -0.234572612     -0.21302541     -0.20670108     -0.20037675    -0.184556505     -0.16873626     -0.13738533    -0.075967232
                         0     -0.21003836     -0.19296328     -0.17086213     -0.16332568     -0.15662697     -0.14094275     -0.12882634     -0.10819305     -0.05337792
                         2   -0.1661675775   -0.1500042525     -0.13215337     -0.12590643     -0.11965949    -0.108234615     -0.09680974     -0.07115575   -0.0201145425
                         4    -0.122296795    -0.107045225     -0.08801127     -0.08375818     -0.07950509     -0.06998306     -0.06046103     -0.03411845     0.013148835
                         6   -0.0784260125   -0.0640861975     -0.04679747    -0.044457945     -0.04211842     -0.03097713     -0.01983584      0.00291885    0.0464122125
                         8     -0.03455523     -0.02112717       -0.007795     -0.00520218     -0.00438194      0.00799205      0.01722008      0.03995615      0.07967559
                        10      0.03234503   0.02726372667      0.02820888     0.025366505      0.02252413      0.03679878      0.05107343      0.06516573    0.1075227033
                        12      0.09924529   0.07565462333      0.05922107      0.05668938      0.05415769      0.05335641      0.05255513      0.09037531    0.1353698167
                        14      0.16614555      0.12404552      0.09332243      0.08869336      0.08991078      0.09921818      0.09859129      0.11558489      0.16321693
                        16    0.2155262187      0.21105114      0.17471409       0.1669281      0.15914211      0.15330648      0.14747085    0.1871618233    0.1987292112
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
        </sum>
        <value>0</value>
      </ifthen>
    </function>
    <function name="aero/coefficient/Cn_damage">
      <description>Cn increment of the active damage case: per case, its table over the case's alpha x beta grid times its state</description>
      <ifthen>
        <gt><property>damage/state</property><value>0</value></gt>
        <sum>
          <value>0</value>
          <!-- case 1: Rudder Off -->
          <ifthen>
            <gt><property>damage/rudder-loss</property><value>0</value></gt>
            <product>
              <property>damage/rudder-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5      0.01716667    0.0105496375     0.003932605    0.0019663025               0   -0.0019663025    -0.003932605   -0.0105496375     -0.01716667
                        -2     0.017758471     0.010560304       0.0039001      0.00195005               0     -0.00195005      -0.0039001    -0.010560304    -0.017758471
                         0     0.018153005       0.0086303      0.00348407     0.001825615               0    -0.001825615     -0.00348407      -0.0086303    -0.018153005
                         2   0.01810891875   0.00872471875      0.00269407     0.001347035               0    -0.001347035     -0.00269407  -0.00872471875  -0.01810891875
                         4    0.0180648325    0.0088191375       0.0020015      0.00100075               0     -0.00100075      -0.0020015   -0.0088191375   -0.0180648325
                         6   0.01802074625   0.00891355625     0.002315215    0.0011576075               0   -0.0011576075    -0.002315215  -0.00891355625  -0.01802074625
                         8      0.01797666     0.009007975      0.00363268     0.001623755               0    -0.001623755     -0.00363268    -0.009007975     -0.01797666
                        10   0.01642633333  0.008612321667     0.003986885    0.0019934425               0   -0.0019934425    -0.003986885 -0.008612321667  -0.01642633333
                        12   0.01487600667  0.008216668333      0.00474021     0.002370105               0    -0.002370105     -0.00474021 -0.008216668333  -0.01487600667
                        14      0.01332568     0.007821015     0.003625155     0.001468185               0    -0.001468185    -0.003625155    -0.007821015     -0.01332568
                        16   0.01168048875  0.007685903333       0.0037638       0.0018819               0      -0.0018819      -0.0037638 -0.007685903333  -0.01168048875
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 2: Vertical Tail Off -->
          <ifthen>
            <gt><property>damage/vertical-tail-loss</property><value>0</value></gt>
            <product>
              <property>damage/vertical-tail-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5    0.0593806575   0.04111019375      0.02283973     0.011419865               0    -0.011419865     -0.02283973  -0.04111019375   -0.0593806575
                        -2     0.064428471     0.045370397      0.02290306      0.01145153               0     -0.01145153     -0.02290306    -0.045370397    -0.064428471
                         0      0.06779368     0.045585165     0.022800795      0.01120631               0     -0.01120631    -0.022800795    -0.045585165     -0.06779368
                         2   0.06796130625     0.045646485      0.02197213     0.010986065               0    -0.010986065     -0.02197213    -0.045646485  -0.06796130625
                         4    0.0681289325     0.045707805      0.02126531     0.010632655               0    -0.010632655     -0.02126531    -0.045707805   -0.0681289325
                         6   0.06829655875     0.045769125     0.021222755    0.0106113775               0   -0.0106113775    -0.021222755    -0.045769125  -0.06829655875
                         8     0.068464185     0.045830445      0.02139848     0.010985845               0    -0.010985845     -0.02139848    -0.045830445    -0.068464185
                        10   0.06545675667   0.04353764167      0.02147124      0.01073562               0     -0.01073562     -0.02147124  -0.04353764167  -0.06545675667
                        12   0.06244932833   0.04124483833     0.021943595    0.0109717975               0   -0.0109717975    -0.021943595  -0.04124483833  -0.06244932833
                        14       0.0594419     0.038952035      0.02045912     0.010675685               0    -0.010675685     -0.02045912    -0.038952035      -0.0594419
                        16   0.05164998625   0.03664491167      0.01786859     0.008934295               0    -0.008934295     -0.01786859  -0.03664491167  -0.05164998625
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 3: Left Outboard Flap Off -->
          <ifthen>
            <gt><property>damage/left-outboard-flap-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-outboard-flap-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5     -0.00164119    -0.001423275     -0.00120536     -0.00111557     -0.00102578     -0.00083303     -0.00064028   -0.0004932175    -0.000346155
                        -2    -0.001986574    -0.001875062     -0.00150371     -0.00140596     -0.00130821     -0.00116587     -0.00102353    -0.000756036    -0.000568524
                         0     -0.00221683     -0.00253093     -0.00203586     -0.00162904     -0.00149221     -0.00135397     -0.00120319     -0.00106608     -0.00071677
                         2   -0.0024057725    -0.002763905     -0.00237733    -0.002025145     -0.00167296    -0.001577995     -0.00148303   -0.0013520175   -0.0009587075
                         4    -0.002594715     -0.00299688     -0.00277997    -0.002473605     -0.00216724    -0.002026285     -0.00188533    -0.001637955    -0.001200645
                         6   -0.0027836575    -0.003229855     -0.00301243    -0.002790805     -0.00256918    -0.002372415     -0.00217565   -0.0019238925   -0.0014425825
                         8      -0.0029726     -0.00346283     -0.00291964     -0.00308429     -0.00293238     -0.00285855      -0.0025204     -0.00220983     -0.00168452
                        10 -0.002382466667 -0.002913896667     -0.00169565      -0.0016774     -0.00165915      -0.0010521     -0.00044505 -0.001514003333 -0.001672253333
                        12 -0.001792333333 -0.002364963333     -0.00188635      -0.0011635     -0.00044065    -0.001663915     -0.00288718 -0.0008181766667 -0.001659986667
                        14      -0.0012022     -0.00181603     -0.00149174     -0.00171348     -0.00183306     -0.00152011     -0.00103328     -0.00012235     -0.00164772
                        16   -0.0007786775 -0.001155086667      -0.0011896     -0.00119466     -0.00119972    -0.001207675     -0.00121563 -0.0006844233333  -0.00127095375
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 4: Left Wingtip(25%) Off -->
          <ifthen>
            <gt><property>damage/left-wingtip-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-wingtip-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5      0.00029848      0.00035335      0.00040822      0.00060083      0.00079344      0.00076899      0.00074454      0.00102164      0.00129874
                        -2     0.000611134      0.00062836      0.00060541      0.00060126      0.00059711      0.00043689      0.00027667     0.000395548     0.000566332
                         0      0.00081957      0.00068622       0.0004098      0.00057208      0.00060889       0.0005445      0.00049895      0.00033254       7.806e-05
                         2   -0.0002875175   -0.0003733175       4.618e-05      0.00024816      0.00045014     0.000441885      0.00043363    -0.000307015   -0.0004730575
                         4    -0.001394605    -0.001432855     -0.00081216     -0.00060982     -0.00040748     -0.00032073     -0.00023398     -0.00094657    -0.001024175
                         6   -0.0025016925   -0.0024923925     -0.00178766    -0.001634065     -0.00148047    -0.001283285      -0.0010861    -0.001586125   -0.0015752925
                         8     -0.00360878     -0.00355193     -0.00294419     -0.00280837     -0.00273579     -0.00250535     -0.00251638     -0.00222568     -0.00212641
                        10 -0.002715593333 -0.002752853333     -0.00285205    -0.002580735     -0.00230942    -0.001651625     -0.00099383 -0.001167853333 -0.001369203333
                        12 -0.001822406667 -0.001953776667     -0.00128696    -0.000960295     -0.00063363     -0.00121175     -0.00178987 -0.0001100266667 -0.0006119966667
                        14     -0.00092922      -0.0011547     -0.00032406     -0.00013766      -3.747e-05      0.00023912      0.00069303       0.0009478      0.00014521
                        16  -0.00108019625 -0.0004383933333     -0.00025303     0.000125075      0.00050318     0.000770575      0.00103797 0.0007347133333   0.00021134125
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 5: Left Elevator Off -->
          <ifthen>
            <gt><property>damage/left-elevator-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-elevator-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5     -0.00245228     -0.00262283     -0.00279338      -0.0025845     -0.00237562    -0.002430775     -0.00248593     -0.00193919     -0.00139245
                        -2    -0.001938278    -0.002179944     -0.00268883    -0.002397175     -0.00210552     -0.00220471      -0.0023039    -0.002157472    -0.001707348
                         0     -0.00159561     -0.00212174     -0.00275896     -0.00241579     -0.00220645     -0.00237561     -0.00229115     -0.00198094     -0.00191728
                         2     -0.00166716   -0.0021614025      -0.0026759     -0.00233754     -0.00199918      -0.0020609     -0.00212262     -0.00201335      -0.0020874
                         4     -0.00173871    -0.002201065      -0.0026039     -0.00235295       -0.002102      -0.0021083      -0.0021146     -0.00204576     -0.00225752
                         6     -0.00181026   -0.0022407275     -0.00250334     -0.00228839     -0.00207344    -0.002013925     -0.00195441     -0.00207817     -0.00242764
                         8     -0.00188181     -0.00228039     -0.00235351     -0.00234875     -0.00238022     -0.00239315     -0.00231083     -0.00211058     -0.00259776
                        10 -0.001930023333 -0.002353586667     -0.00233836    -0.001624405     -0.00091045     -0.00094286     -0.00097527 -0.001811926667 -0.002463336667
                        12 -0.001978236667 -0.002426783333     -0.00254615    -0.001570594 -0.0007716066667    -0.001749784     -0.00323082 -0.001513273333 -0.002328913333
                        14     -0.00202645     -0.00249998     -0.00229297     -0.00246885       -0.002023     -0.00199546     -0.00165564     -0.00121462     -0.00219449
                        16    -0.001931925     -0.00208019     -0.00109221    -0.001345535     -0.00159886     -0.00191272     -0.00222658     -0.00137002     -0.00191177
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <!-- case 6: Left Stabilizer Off -->
          <ifthen>
            <gt><property>damage/left-stabilizer-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-stabilizer-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <independentVar lookup="column">aero/beta-deg</independentVar>
                <tableData>
                                       -12              -8              -4              -2               0               2               4               8              12
                        -5      0.00218188      0.00236717      0.00255246     0.002617905      0.00268335     0.002185795      0.00168824    0.0002265425    -0.001235155
                        -2       0.0020146     0.002239246      0.00218425     0.002278425       0.0023726      0.00193199      0.00149138     -0.00040619     -0.00229963
                         0      0.00190308      0.00228515       0.0017471      0.00198042      0.00194273       0.0016042      0.00110098      0.00061113     -0.00300928
                         2     0.001604725      0.00179029       0.0013457      0.00148171      0.00161772     0.001299005      0.00098029    0.0001134625   -0.0030006075
                         4      0.00130637      0.00129543      0.00073552     0.000883475      0.00103143      0.00077422      0.00051701    -0.000384205    -0.002991935
                         6     0.001008015      0.00080057      0.00033613      0.00039943      0.00046273     0.000259245       5.576e-05   -0.0008818725   -0.0029832625
                         8      0.00070966      0.00030571      -6.376e-05       5.424e-05     -0.00022022     -0.00035992     -0.00061936     -0.00137954     -0.00297459
                        10 -0.0006388966667     -0.00099903     -0.00059458    -0.000479105     -0.00036363     -0.00014901       6.561e-05 -0.001445446667 -0.003269726667
                        12 -0.001987453333     -0.00230377      -0.0015676    -0.001283465     -0.00099933     -0.00161261     -0.00222589 -0.001511353333 -0.003564863333
                        14     -0.00333601     -0.00360851      -0.0023337     -0.00279662     -0.00242939     -0.00211059     -0.00123316     -0.00157726        -0.00386
                        16  -0.00359909125 -0.003674466667     -0.00372501     -0.00340198     -0.00307895     -0.00323516     -0.00339137 -0.002922976667      -0.0040588
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
        </sum>
        <value>0</value>
      </ifthen>
    </function>
    <function name="aero/coefficient/CX_qhat_factor">
      <description>Factor on the nominal CX_qhat contribution: 1 - sum of state x (1 - scale(alpha)), cases 5, 6</description>
      <ifthen>
        <gt><property>damage/state</property><value>0</value></gt>
        <difference>
          <value>1</value>
          <sum>
            <value>0</value>
            <ifthen>
              <gt><property>damage/left-elevator-loss</property><value>0</value></gt>
              <product>
                <property>damage/left-elevator-loss</property>
                <table>
                  <independentVar lookup="row">aero/alpha-deg</independentVar>
                  <tableData>
                          -5              0
                          -2        0.00438
                           0         0.0073
                           2        0.01805
                           4         0.0288
                           6         0.0239
                           8          0.019
                          10         0.0666
                          12         0.0645
                          14          0.077
                          16         0.0574
                  </tableData>
                </table>
              </product>
              <value>0</value>
            </ifthen>
            <ifthen>
              <gt><property>damage/left-stabilizer-loss</property><value>0</value></gt>
              <product>
                <property>damage/left-stabilizer-loss</property>
                <table>
                  <independentVar lookup="row">aero/alpha-deg</independentVar>
                  <tableData>
                          -5              0
                          -2        0.01374
                           0         0.0229
                           2         0.0564
                           4         0.0899
                           6         0.0746
                           8         0.0593
                          10         0.2081
                          12         0.2015
                          14         0.2407
                          16         0.1794
                  </tableData>
                </table>
              </product>
              <value>0</value>
            </ifthen>
          </sum>
        </difference>
        <value>1</value>
      </ifthen>
    </function>
    <function name="aero/coefficient/CZ_qhat_factor">
      <description>Factor on the nominal CZ_qhat contribution: 1 - sum of state x (1 - scale(alpha)), cases 5, 6</description>
      <ifthen>
        <gt><property>damage/state</property><value>0</value></gt>
        <difference>
          <value>1</value>
          <sum>
            <value>0</value>
            <ifthen>
              <gt><property>damage/left-elevator-loss</property><value>0</value></gt>
              <product>
                <property>damage/left-elevator-loss</property>
                <table>
                  <independentVar lookup="row">aero/alpha-deg</independentVar>
                  <tableData>
                          -5         0.0982
                          -2        0.11506
                           0         0.1263
                           2         0.1067
                           4         0.0871
                           6         0.0692
                           8         0.0513
                          10         0.0552
                          12         0.0451
                          14         0.0397
                          16         0.0403
                  </tableData>
                </table>
              </product>
              <value>0</value>
            </ifthen>
            <ifthen>
              <gt><property>damage/left-stabilizer-loss</property><value>0</value></gt>
              <product>
                <property>damage/left-stabilizer-loss</property>
                <table>
                  <independentVar lookup="row">aero/alpha-deg</independentVar>
                  <tableData>
                          -5         0.3068
                          -2        0.35942
                           0         0.3945
                           2         0.3334
                           4         0.2723
                           6        0.21635
                           8         0.1604
                          10         0.1725
                          12         0.1409
                          14         0.1239
                          16          0.126
                  </tableData>
                </table>
              </product>
              <value>0</value>
            </ifthen>
          </sum>
        </difference>
        <value>1</value>
      </ifthen>
    </function>
    <function name="aero/coefficient/Cm_qhat_factor">
      <description>Factor on the nominal Cm_qhat contribution: 1 - sum of state x (1 - scale(alpha)), cases 5, 6</description>
      <ifthen>
        <gt><property>damage/state</property><value>0</value></gt>
        <difference>
          <value>1</value>
          <sum>
            <value>0</value>
            <ifthen>
              <gt><property>damage/left-elevator-loss</property><value>0</value></gt>
              <product>
                <property>damage/left-elevator-loss</property>
                <table>
                  <independentVar lookup="row">aero/alpha-deg</independentVar>
                  <tableData>
                          -5         0.1693
                          -2        0.17332
                           0          0.176
                           2         0.1814
                           4         0.1868
                           6         0.1868
                           8         0.1868
                          10         0.1748
                          12         0.1758
                          14         0.1652
                          16          0.163
                  </tableData>
                </table>
              </product>
              <value>0</value>
            </ifthen>
            <ifthen>
              <gt><property>damage/left-stabilizer-loss</property><value>0</value></gt>
              <product>
                <property>damage/left-stabilizer-loss</property>
                <table>
                  <independentVar lookup="row">aero/alpha-deg</independentVar>
                  <tableData>
                          -5         0.5292
                          -2        0.54168
                           0           0.55
                           2        0.56685
                           4         0.5837
                           6         0.5838
                           8         0.5839
                          10         0.5462
                          12         0.5495
                          14         0.5161
                          16         0.5095
                  </tableData>
                </table>
              </product>
              <value>0</value>
            </ifthen>
          </sum>
        </difference>
        <value>1</value>
      </ifthen>
    </function>
    <function name="aero/coefficient/Cl_qhat_increment">
      <description>Increment of the Cl_qhat derivative: sum of state x increment(alpha), cases 5, 6</description>
      <ifthen>
        <gt><property>damage/state</property><value>0</value></gt>
        <sum>
          <value>0</value>
          <ifthen>
            <gt><property>damage/left-elevator-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-elevator-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <tableData>
                        -5     -0.1194976
                        -2    -0.13556032
                         0     -0.1462688
                         2     -0.1486368
                         4     -0.1510048
                         6      -0.140152
                         8     -0.1292992
                        10     -0.1165024
                        12     -0.0993728
                        14     -0.1100416
                        16     -0.1451936
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <ifthen>
            <gt><property>damage/left-stabilizer-loss</property><value>0</value></gt>
            <product>
              <property>damage/left-stabilizer-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <tableData>
                        -5       -0.37343
                        -2      -0.423626
                         0       -0.45709
                         2       -0.46449
                         4       -0.47189
                         6      -0.437975
                         8       -0.40406
                        10       -0.36407
                        12       -0.31054
                        14       -0.34388
                        16       -0.45373
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
        </sum>
        <value>0</value>
      </ifthen>
    </function>
    <function name="aero/coefficient/Cl_phat_factor">
      <description>Factor on the nominal Cl_phat contribution: 1 - sum of state x (1 - scale(alpha)), cases 3, 4</description>
      <ifthen>
        <gt><property>damage/state</property><value>0</value></gt>
        <difference>
          <value>1</value>
          <sum>
            <value>0</value>
            <ifthen>
              <gt><property>damage/left-outboard-flap-loss</property><value>0</value></gt>
              <product>
                <property>damage/left-outboard-flap-loss</property>
                <table>
                  <independentVar lookup="row">aero/alpha-deg</independentVar>
                  <tableData>
                          -5         0.1216
                          -2        0.08098
                           0         0.0539
                           2        0.05175
                           4         0.0496
                           6        0.03475
                           8         0.0199
                          10              0
                          12         0.3881
                          14         0.3867
                          16        0.23595
                  </tableData>
                </table>
              </product>
              <value>0</value>
            </ifthen>
            <ifthen>
              <gt><property>damage/left-wingtip-loss</property><value>0</value></gt>
              <product>
                <property>damage/left-wingtip-loss</property>
                <table>
                  <independentVar lookup="row">aero/alpha-deg</independentVar>
                  <tableData>
                          -5         0.1959
                          -2        0.24444
                           0         0.2768
                           2        0.27225
                           4         0.2677
                           6        0.24785
                           8          0.228
                          10         0.0821
                          12         0.2708
                          14         0.2708
                          16         0.2708
                  </tableData>
                </table>
              </product>
              <value>0</value>
            </ifthen>
          </sum>
        </difference>
        <value>1</value>
      </ifthen>
    </function>
    <function name="aero/coefficient/CY_rhat_factor">
      <description>Factor on the nominal CY_rhat contribution: 1 - sum of state x (1 - scale(alpha)), cases 1</description>
      <ifthen>
        <gt><property>damage/state</property><value>0</value></gt>
        <difference>
          <value>1</value>
          <sum>
            <value>0</value>
            <ifthen>
              <gt><property>damage/rudder-loss</property><value>0</value></gt>
              <product>
                <property>damage/rudder-loss</property>
                <table>
                  <independentVar lookup="row">aero/alpha-deg</independentVar>
                  <tableData>
                          -5         0.2615
                          -2        0.25442
                           0         0.2497
                           2         0.2487
                           4         0.2477
                           6        0.24555
                           8         0.2434
                          10          0.243
                          12         0.2958
                          14         0.3563
                          16        0.40145
                  </tableData>
                </table>
              </product>
              <value>0</value>
            </ifthen>
          </sum>
        </difference>
        <value>1</value>
      </ifthen>
    </function>
    <function name="aero/coefficient/CY_rhat_increment">
      <description>Increment of the CY_rhat derivative: sum of state x increment(alpha), cases 1, 2</description>
      <ifthen>
        <gt><property>damage/state</property><value>0</value></gt>
        <sum>
          <value>0</value>
          <ifthen>
            <gt><property>damage/rudder-loss</property><value>0</value></gt>
            <product>
              <property>damage/rudder-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <tableData>
                        -5       -0.22642
                        -2       -0.22336
                         0       -0.22132
                         2       -0.22277
                         4       -0.22422
                         6      -0.225175
                         8       -0.22613
                        10       -0.22318
                        12       -0.27121
                        14       -0.29118
                        16          -0.27
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
          <ifthen>
            <gt><property>damage/vertical-tail-loss</property><value>0</value></gt>
            <product>
              <property>damage/vertical-tail-loss</property>
              <table>
                <independentVar lookup="row">aero/alpha-deg</independentVar>
                <tableData>
                        -5          -0.57
                        -2      -0.574746
                         0       -0.57791
                         2      -0.595115
                         4       -0.61232
                         6      -0.655665
                         8       -0.69901
                        10        -0.7689
                        12        -0.7997
                        14       -0.80669
                        16       -0.81262
                </tableData>
              </table>
            </product>
            <value>0</value>
          </ifthen>
        </sum>
        <value>0</value>
      </ifthen>
    </function>
    <function name="aero/coefficient/Cl_rhat_factor">
      <description>Factor on the nominal Cl_rhat contribution: 1 - sum of state x (1 - scale(alpha)), cases 1, 2</description>
      <ifthen>
        <gt><property>damage/state</property><value>0</value></gt>
        <difference>
          <value>1</value>
          <sum>
            <value>0</value>
            <ifthen>
              <gt><property>damage/rudder-loss</property><value>0</value></gt>
              <product>
                <property>damage/rudder-loss</property>
                <table>
                  <independentVar lookup="row">aero/alpha-deg</independentVar>
                  <tableData>
                          -5         0.2633
                          -2         0.2633
                           0         0.2633
                           2         0.2129
                           4         0.1625
                           6         0.1425
                           8         0.1225
                          10         0.0874
                          12         0.0886
                          14         0.0752
                          16         0.0612
                  </tableData>
                </table>
              </product>
              <value>0</value>
            </ifthen>
            <ifthen>
              <gt><property>damage/vertical-tail-loss</property><value>0</value></gt>
              <product>
                <property>damage/vertical-tail-loss</property>
                <table>
                  <independentVar lookup="row">aero/alpha-deg</independentVar>
                  <tableData>
                          -5         0.7033
                          -2         0.7033
                           0         0.7033
                           2         0.5611
                           4         0.4189
                           6         0.3445
                           8         0.2701
                          10         0.1456
                          12          0.142
                          14         0.1368
                          16         0.1184
                  </tableData>
                </table>
              </product>
              <value>0</value>
            </ifthen>
          </sum>
        </difference>
        <value>1</value>
      </ifthen>
    </function>
    <function name="aero/coefficient/Cn_rhat_factor">
      <description>Factor on the nominal Cn_rhat contribution: 1 - sum of state x (1 - scale(alpha)), cases 1, 2</description>
      <ifthen>
        <gt><property>damage/state</property><value>0</value></gt>
        <difference>
          <value>1</value>
          <sum>
            <value>0</value>
            <ifthen>
              <gt><property>damage/rudder-loss</property><value>0</value></gt>
              <product>
                <property>damage/rudder-loss</property>
                <table>
                  <independentVar lookup="row">aero/alpha-deg</independentVar>
                  <tableData>
                          -5         0.3527
                          -2        0.33638
                           0         0.3255
                           2          0.319
                           4         0.3125
                           6         0.3085
                           8         0.3045
                          10         0.3233
                          12         0.3355
                          14         0.3357
                          16         0.3219
                  </tableData>
                </table>
              </product>
              <value>0</value>
            </ifthen>
            <ifthen>
              <gt><property>damage/vertical-tail-loss</property><value>0</value></gt>
              <product>
                <property>damage/vertical-tail-loss</property>
                <table>
                  <independentVar lookup="row">aero/alpha-deg</independentVar>
                  <tableData>
                          -5         0.8903
                          -2        0.88484
                           0         0.8812
                           2         0.8778
                           4         0.8744
                           6        0.89875
                           8         0.9231
                          10              1
                          12         0.9754
                          14         0.9483
                          16         0.9496
                  </tableData>
                </table>
              </product>
              <value>0</value>
            </ifthen>
          </sum>
        </difference>
        <value>1</value>
      </ifthen>
    </function>
    <!-- generated by tools/gtm_aero_tables.py: end damage -->

    <!-- Elevator: two halves, each half the effect of the whole (per deg, TE down +); the lift
         of each half rolls the aircraft at its spanwise arm. The left half times its
         effectiveness (0 once it is lost). -->
    <function name="aero/coefficient/CL_elevator_left">
      <description>Lift of the left elevator half</description>
      <product>
        <value>0.5</value>
        <property>fcs/left-elevator-pos-rad</property>
        <value>57.2957795</value>
        <property>damage/left-elevator-effectiveness</property>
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
    <function name="aero/coefficient/CL_elevator_right">
      <description>Lift of the right elevator half</description>
      <product>
        <value>0.5</value>
        <property>fcs/right-elevator-pos-rad</property>
        <value>57.2957795</value>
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
    <function name="aero/coefficient/Cm_elevator_left">
      <description>Pitching moment of the left elevator half</description>
      <product>
        <value>0.5</value>
        <property>fcs/left-elevator-pos-rad</property>
        <value>57.2957795</value>
        <property>damage/left-elevator-effectiveness</property>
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
    <function name="aero/coefficient/Cm_elevator_right">
      <description>Pitching moment of the right elevator half</description>
      <product>
        <value>0.5</value>
        <property>fcs/right-elevator-pos-rad</property>
        <value>57.2957795</value>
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
    <function name="aero/coefficient/Cl_elevator">
      <description>Rolling moment of the elevator halves' lift at their arm (left lift rolls right)</description>
      <product>
        <difference>
          <property>aero/coefficient/CL_elevator_left</property>
          <property>aero/coefficient/CL_elevator_right</property>
        </difference>
        <property>aero/elevator-half-arm-ft</property>
        <quotient>
          <value>1</value>
          <property>metrics/bw-ft</property>
        </quotient>
      </product>
    </function>

    <!-- Stabilizer: two halves of one surface, each half the effect of the whole (per deg, TE
         down +); its lift, which the figures do not give, is Cm_stab x CL_elev/Cm_elev (the
         elevator's tail-arm ratio). The left half times its effectiveness. -->
    <function name="aero/coefficient/CL_stabilizer_left">
      <description>Lift of the left stabilizer half</description>
      <product>
        <value>0.5</value>
        <property>fcs/left-stabilizer-pos-rad</property>
        <value>57.2957795</value>
        <property>damage/left-stabilizer-effectiveness</property>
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
    <function name="aero/coefficient/CL_stabilizer_right">
      <description>Lift of the right stabilizer half</description>
      <product>
        <value>0.5</value>
        <property>fcs/right-stabilizer-pos-rad</property>
        <value>57.2957795</value>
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
    <function name="aero/coefficient/Cm_stabilizer_left">
      <description>Pitching moment of the left stabilizer half</description>
      <product>
        <value>0.5</value>
        <property>fcs/left-stabilizer-pos-rad</property>
        <value>57.2957795</value>
        <property>damage/left-stabilizer-effectiveness</property>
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
    <function name="aero/coefficient/Cm_stabilizer_right">
      <description>Pitching moment of the right stabilizer half</description>
      <product>
        <value>0.5</value>
        <property>fcs/right-stabilizer-pos-rad</property>
        <value>57.2957795</value>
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
    <function name="aero/coefficient/Cl_stabilizer">
      <description>Rolling moment of the stabilizer halves' lift at their arm (left lift rolls right)</description>
      <product>
        <difference>
          <property>aero/coefficient/CL_stabilizer_left</property>
          <property>aero/coefficient/CL_stabilizer_right</property>
        </difference>
        <property>aero/stabilizer-half-arm-ft</property>
        <quotient>
          <value>1</value>
          <property>metrics/bw-ft</property>
        </quotient>
      </product>
    </function>

    <!-- Ailerons, nonlinear: the figures' +-10 and +-20 deg increments of the right aileron at
         alpha 4 deg, interpolated in deflection. The left aileron is the mirror image (CY, Cl,
         Cn change sign), times its effectiveness (0 once the wing tip is lost). -->
    <function name="aero/coefficient/CL_right_aileron">
      <description>Lift of the right aileron</description>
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
    </function>
    <function name="aero/coefficient/CL_left_aileron">
      <description>Lift of the left aileron</description>
      <product>
        <property>damage/left-aileron-effectiveness</property>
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
      </product>
    </function>
    <function name="aero/coefficient/CD_right_aileron">
      <description>Drag of the right aileron</description>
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
    </function>
    <function name="aero/coefficient/CD_left_aileron">
      <description>Drag of the left aileron</description>
      <product>
        <property>damage/left-aileron-effectiveness</property>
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
      </product>
    </function>
    <function name="aero/coefficient/CY_right_aileron">
      <description>Side force of the right aileron</description>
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
    </function>
    <function name="aero/coefficient/CY_left_aileron">
      <description>Side force of the left aileron (mirror image)</description>
      <product>
        <value>-1</value>
        <property>damage/left-aileron-effectiveness</property>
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
      </product>
    </function>
    <function name="aero/coefficient/Cl_right_aileron">
      <description>Rolling moment of the right aileron, scaled over alpha by Cl_right_aileron_per_deg(alpha)/its 4 deg value</description>
      <product>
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
    <function name="aero/coefficient/Cl_left_aileron">
      <description>Rolling moment of the left aileron (mirror image)</description>
      <product>
        <value>-1</value>
        <property>damage/left-aileron-effectiveness</property>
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
    <function name="aero/coefficient/Cn_right_aileron">
      <description>Yawing moment of the right aileron</description>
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
    </function>
    <function name="aero/coefficient/Cn_left_aileron">
      <description>Yawing moment of the left aileron (mirror image)</description>
      <product>
        <value>-1</value>
        <property>damage/left-aileron-effectiveness</property>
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
      </product>
    </function>
    <function name="aero/coefficient/Cn_aileron_alpha">
      <description>Alpha dependence of the aileron yaw derivative about its alpha 4 deg value (right - left mirror)</description>
      <product>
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
        <value>57.2957795</value>
      </product>
    </function>

    <!-- Roll spoilers (up +): the figures' 0/30/65 deg table; the left one is the mirror image. -->
    <function name="aero/coefficient/CL_right_spoiler">
      <description>Lift of the right roll spoiler</description>
      <table>
        <independentVar lookup="row">fcs/right-spoiler-pos-rad</independentVar>
        <tableData>
                 0           0
          0.523599     -0.1002
           1.13446     -0.2219
        </tableData>
      </table>
    </function>
    <function name="aero/coefficient/CL_left_spoiler">
      <description>Lift of the left roll spoiler</description>
      <table>
        <independentVar lookup="row">fcs/left-spoiler-pos-rad</independentVar>
        <tableData>
                 0           0
          0.523599     -0.1002
           1.13446     -0.2219
        </tableData>
      </table>
    </function>
    <function name="aero/coefficient/CD_right_spoiler">
      <description>Drag of the right roll spoiler</description>
      <table>
        <independentVar lookup="row">fcs/right-spoiler-pos-rad</independentVar>
        <tableData>
                 0           0
          0.523599      0.0067
           1.13446      0.0286
        </tableData>
      </table>
    </function>
    <function name="aero/coefficient/CD_left_spoiler">
      <description>Drag of the left roll spoiler</description>
      <table>
        <independentVar lookup="row">fcs/left-spoiler-pos-rad</independentVar>
        <tableData>
                 0           0
          0.523599      0.0067
           1.13446      0.0286
        </tableData>
      </table>
    </function>
    <function name="aero/coefficient/CY_spoilers">
      <description>Side force of the roll spoilers (right - left mirror)</description>
      <difference>
        <table>
          <independentVar lookup="row">fcs/right-spoiler-pos-rad</independentVar>
          <tableData>
                   0           0
            0.523599     -0.0048
             1.13446     -0.0103
          </tableData>
        </table>
        <table>
          <independentVar lookup="row">fcs/left-spoiler-pos-rad</independentVar>
          <tableData>
                   0           0
            0.523599     -0.0048
             1.13446     -0.0103
          </tableData>
        </table>
      </difference>
    </function>
    <function name="aero/coefficient/Cl_spoilers">
      <description>Rolling moment of the roll spoilers (right - left mirror)</description>
      <difference>
        <table>
          <independentVar lookup="row">fcs/right-spoiler-pos-rad</independentVar>
          <tableData>
                   0           0
            0.523599      0.0209
             1.13446       0.041
          </tableData>
        </table>
        <table>
          <independentVar lookup="row">fcs/left-spoiler-pos-rad</independentVar>
          <tableData>
                   0           0
            0.523599      0.0209
             1.13446       0.041
          </tableData>
        </table>
      </difference>
    </function>
    <function name="aero/coefficient/Cn_spoilers">
      <description>Yawing moment of the roll spoilers (right - left mirror)</description>
      <difference>
        <table>
          <independentVar lookup="row">fcs/right-spoiler-pos-rad</independentVar>
          <tableData>
                   0           0
            0.523599      0.0067
             1.13446      0.0169
          </tableData>
        </table>
        <table>
          <independentVar lookup="row">fcs/left-spoiler-pos-rad</independentVar>
          <tableData>
                   0           0
            0.523599      0.0067
             1.13446      0.0169
          </tableData>
        </table>
      </difference>
    </function>

    <!-- Rudder: CY, Cl, Cn = derivative(alpha) x an effective deflection that reproduces the
         figures' 10 and 30 deg values at alpha 4 deg; CL and CD from the table, even in
         deflection. All times its effectiveness (0 once it is lost). -->
    <function name="aero/coefficient/CL_rudder">
      <description>Lift of the rudder</description>
      <product>
        <property>damage/rudder-effectiveness</property>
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
    <function name="aero/coefficient/CD_rudder">
      <description>Drag of the rudder</description>
      <product>
        <property>damage/rudder-effectiveness</property>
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
    <function name="aero/coefficient/CY_rudder">
      <description>Side force of the rudder</description>
      <product>
        <property>damage/rudder-effectiveness</property>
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
    <function name="aero/coefficient/Cl_rudder">
      <description>Rolling moment of the rudder</description>
      <product>
        <property>damage/rudder-effectiveness</property>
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
    <function name="aero/coefficient/Cn_rudder">
      <description>Yawing moment of the rudder</description>
      <product>
        <property>damage/rudder-effectiveness</property>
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

    <!-- Lift and drag of the surfaces (stability axes), turned into X and Z by the axes. -->
    <function name="aero/coefficient/CL_controls">
      <description>Lift of every control surface</description>
      <sum>
        <property>aero/coefficient/CL_elevator_left</property>
        <property>aero/coefficient/CL_elevator_right</property>
        <property>aero/coefficient/CL_stabilizer_left</property>
        <property>aero/coefficient/CL_stabilizer_right</property>
        <property>aero/coefficient/CL_right_aileron</property>
        <property>aero/coefficient/CL_left_aileron</property>
        <property>aero/coefficient/CL_right_spoiler</property>
        <property>aero/coefficient/CL_left_spoiler</property>
        <property>aero/coefficient/CL_rudder</property>
      </sum>
    </function>
    <function name="aero/coefficient/CD_controls">
      <description>Drag of every control surface</description>
      <sum>
        <property>aero/coefficient/CD_right_aileron</property>
        <property>aero/coefficient/CD_left_aileron</property>
        <property>aero/coefficient/CD_right_spoiler</property>
        <property>aero/coefficient/CD_left_spoiler</property>
        <property>aero/coefficient/CD_rudder</property>
      </sum>
    </function>

    <!-- Normalized rates (phat = p b/2V, qhat = q cbar/2V, rhat = r b/2V). -->
    <function name="aero/phat">
      <product>
        <property>aero/bi2vel</property>
        <property>velocities/p-aero-rad_sec</property>
      </product>
    </function>
    <function name="aero/qhat">
      <product>
        <property>aero/ci2vel</property>
        <property>velocities/q-aero-rad_sec</property>
      </product>
    </function>
    <function name="aero/rhat">
      <product>
        <property>aero/bi2vel</property>
        <property>velocities/r-aero-rad_sec</property>
      </product>
    </function>
    <function name="aero/coefficient/CL_qhat">
      <description>Lift due to pitch rate (figures' CL_qhat x qhat), before the damage factors</description>
      <product>
        <property>aero/qhat</property>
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

    <axis name="X">
      <function name="aero/force/X_basic">
        <description>Axial force of the clean aircraft (tables and stall extension)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <sum>
            <property>aero/coefficient/CX_basic</property>
            <property>aero/coefficient/CX_stall</property>
          </sum>
        </product>
      </function>
      <function name="aero/force/X_controls">
        <description>Axial force of the surfaces: CL sin(alpha) - CD cos(alpha)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <difference>
            <product>
              <property>aero/coefficient/CL_controls</property>
              <property>aero/sin-alpha</property>
            </product>
            <product>
              <property>aero/coefficient/CD_controls</property>
              <property>aero/cos-alpha</property>
            </product>
          </difference>
        </product>
      </function>
      <function name="aero/force/X_qhat">
        <description>Axial force due to pitch rate: CL_qhat qhat sin(alpha), times the damage factor</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/coefficient/CL_qhat</property>
          <property>aero/sin-alpha</property>
          <property>aero/coefficient/CX_qhat_factor</property>
        </product>
      </function>
      <function name="aero/force/X_damage">
        <description>Axial force increment of the active damage case</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/coefficient/CX_damage</property>
        </product>
      </function>
    </axis>

    <axis name="Y">
      <function name="aero/force/Y_basic">
        <description>Side force of the clean aircraft (tables)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/coefficient/CY_basic</property>
        </product>
      </function>
      <function name="aero/force/Y_controls">
        <description>Side force of the surfaces</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <sum>
            <property>aero/coefficient/CY_right_aileron</property>
            <property>aero/coefficient/CY_left_aileron</property>
            <property>aero/coefficient/CY_spoilers</property>
            <property>aero/coefficient/CY_rudder</property>
          </sum>
        </product>
      </function>
      <function name="aero/force/Y_rhat">
        <description>Side force due to yaw rate: (CY_rhat x factor + increment) rhat</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/rhat</property>
          <sum>
            <product>
              <property>aero/coefficient/CY_rhat_factor</property>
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
            <property>aero/coefficient/CY_rhat_increment</property>
          </sum>
        </product>
      </function>
      <function name="aero/force/Y_damage">
        <description>Side force increment of the active damage case</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/coefficient/CY_damage</property>
        </product>
      </function>
    </axis>

    <axis name="Z">
      <function name="aero/force/Z_basic">
        <description>Normal force of the clean aircraft (tables and stall extension), Z down</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <sum>
            <property>aero/coefficient/CZ_basic</property>
            <property>aero/coefficient/CZ_stall</property>
          </sum>
        </product>
      </function>
      <function name="aero/force/Z_controls">
        <description>Normal force of the surfaces: -CL cos(alpha) - CD sin(alpha)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <value>-1</value>
          <sum>
            <product>
              <property>aero/coefficient/CL_controls</property>
              <property>aero/cos-alpha</property>
            </product>
            <product>
              <property>aero/coefficient/CD_controls</property>
              <property>aero/sin-alpha</property>
            </product>
          </sum>
        </product>
      </function>
      <function name="aero/force/Z_qhat">
        <description>Normal force due to pitch rate: -CL_qhat qhat cos(alpha), times the damage factor</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <value>-1</value>
          <property>aero/coefficient/CL_qhat</property>
          <property>aero/cos-alpha</property>
          <property>aero/coefficient/CZ_qhat_factor</property>
        </product>
      </function>
      <function name="aero/force/Z_damage">
        <description>Normal force increment of the active damage case</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/coefficient/CZ_damage</property>
        </product>
      </function>
    </axis>

    <axis name="ROLL">
      <function name="aero/moment/Cl_basic">
        <description>Rolling moment of the clean aircraft (tables)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/coefficient/Cl_basic</property>
        </product>
      </function>
      <function name="aero/moment/Cl_controls">
        <description>Rolling moment of the surfaces</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <sum>
            <property>aero/coefficient/Cl_right_aileron</property>
            <property>aero/coefficient/Cl_left_aileron</property>
            <property>aero/coefficient/Cl_spoilers</property>
            <property>aero/coefficient/Cl_rudder</property>
            <property>aero/coefficient/Cl_elevator</property>
            <property>aero/coefficient/Cl_stabilizer</property>
          </sum>
        </product>
      </function>
      <function name="aero/moment/Cl_phat">
        <description>Roll damping: Cl_phat phat, times the damage factor</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/phat</property>
          <property>aero/coefficient/Cl_phat_factor</property>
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
        </product>
      </function>
      <function name="aero/moment/Cl_qhat">
        <description>Roll due to pitch rate: the damage increment (nominal 0) x qhat</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/qhat</property>
          <property>aero/coefficient/Cl_qhat_increment</property>
        </product>
      </function>
      <function name="aero/moment/Cl_rhat">
        <description>Roll due to yaw rate: Cl_rhat rhat, times the damage factor</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/rhat</property>
          <property>aero/coefficient/Cl_rhat_factor</property>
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
      <function name="aero/moment/Cl_damage">
        <description>Rolling moment increment of the active damage case</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/coefficient/Cl_damage</property>
        </product>
      </function>
    </axis>

    <axis name="PITCH">
      <function name="aero/moment/Cm_basic">
        <description>Pitching moment of the clean aircraft (tables and stall extension)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <sum>
            <property>aero/coefficient/Cm_basic</property>
            <property>aero/coefficient/Cm_stall</property>
          </sum>
        </product>
      </function>
      <function name="aero/moment/Cm_controls">
        <description>Pitching moment of the elevator and stabilizer halves</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <sum>
            <property>aero/coefficient/Cm_elevator_left</property>
            <property>aero/coefficient/Cm_elevator_right</property>
            <property>aero/coefficient/Cm_stabilizer_left</property>
            <property>aero/coefficient/Cm_stabilizer_right</property>
          </sum>
        </product>
      </function>
      <function name="aero/moment/Cm_qhat">
        <description>Pitch damping: Cm_qhat qhat, times the damage factor</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <property>aero/qhat</property>
          <property>aero/coefficient/Cm_qhat_factor</property>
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
      <function name="aero/moment/Cm_damage">
        <description>Pitching moment increment of the active damage case</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <property>aero/coefficient/Cm_damage</property>
        </product>
      </function>
    </axis>

    <axis name="YAW">
      <function name="aero/moment/Cn_basic">
        <description>Yawing moment of the clean aircraft (tables)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/coefficient/Cn_basic</property>
        </product>
      </function>
      <function name="aero/moment/Cn_controls">
        <description>Yawing moment of the surfaces</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <sum>
            <property>aero/coefficient/Cn_right_aileron</property>
            <property>aero/coefficient/Cn_left_aileron</property>
            <property>aero/coefficient/Cn_aileron_alpha</property>
            <property>aero/coefficient/Cn_spoilers</property>
            <property>aero/coefficient/Cn_rudder</property>
          </sum>
        </product>
      </function>
      <function name="aero/moment/Cn_phat">
        <description>Yaw due to roll rate: Cn_phat phat</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/phat</property>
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
        <description>Yaw damping: Cn_rhat rhat, times the damage factor</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/rhat</property>
          <property>aero/coefficient/Cn_rhat_factor</property>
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
      <function name="aero/moment/Cn_damage">
        <description>Yawing moment increment of the active damage case</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <property>aero/coefficient/Cn_damage</property>
        </product>
      </function>
    </axis>
  </aerodynamics>
</fdm_config>
