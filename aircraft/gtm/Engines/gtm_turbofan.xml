<?xml version="1.0"?>
<!--
  High-bypass turbofan of the GTM-like twin-jet (one of two).

  Rated sea-level static thrust 40,000 lbf: with two engines the 218,500 lb aircraft has a
  thrust/weight of 0.37, in the range of twin-jet transports of this weight, and the design point
  (15,000 ft, Mach 0.6, about 21,000 lbf required in total) needs about 40 % of the available
  thrust, leaving a climb margin.

  Thrust lapse (MilThrust, IdleThrust: fractions of the rated thrust over Mach and density
  altitude) follows  sigma^0.75 * (1 - 0.35 M + 0.30 M^2)  for maximum continuous thrust and
  0.06 * (1 - 1.3 M) * sigma^0.5  for idle, sigma the ISA density ratio. These are the project's
  own engineering approximations of a high-bypass turbofan, not data of a particular engine.
-->
<turbine_engine name="gtm_turbofan">
  <milthrust unit="LBS"> 40000.0 </milthrust>
  <bypassratio>        5.0 </bypassratio>
  <tsfc>              0.60 </tsfc>
  <bleed>             0.00 </bleed>
  <idlen1>            30.0 </idlen1>
  <idlen2>            60.0 </idlen2>
  <maxn1>            100.0 </maxn1>
  <maxn2>            100.0 </maxn2>
  <augmented>          0 </augmented>
  <injected>           0 </injected>

  <function name="IdleThrust">
    <table>
      <independentVar lookup="row">velocities/mach</independentVar>
      <independentVar lookup="column">atmosphere/density-altitude</independentVar>
      <tableData>
            -10000       0   10000   20000   30000   40000   50000
       0.0  0.0691  0.0600  0.0516  0.0438  0.0367  0.0298  0.0234
       0.2  0.0511  0.0444  0.0382  0.0324  0.0272  0.0220  0.0173
       0.4  0.0332  0.0288  0.0247  0.0210  0.0176  0.0143  0.0112
       0.6  0.0152  0.0132  0.0113  0.0096  0.0081  0.0065  0.0052
       0.8  0.0000  0.0000  0.0000  0.0000  0.0000  0.0000  0.0000
       1.0  0.0000  0.0000  0.0000  0.0000  0.0000  0.0000  0.0000
      </tableData>
    </table>
  </function>

  <function name="MilThrust">
    <table>
      <independentVar lookup="row">velocities/mach</independentVar>
      <independentVar lookup="column">atmosphere/density-altitude</independentVar>
      <tableData>
            -10000       0   10000   20000   30000   40000   50000
       0.0  1.2365  1.0000  0.7966  0.6236  0.4784  0.3495  0.2437
       0.2  1.1647  0.9420  0.7504  0.5875  0.4506  0.3292  0.2296
       0.4  1.1227  0.9080  0.7233  0.5663  0.4344  0.3173  0.2213
       0.6  1.1103  0.8980  0.7154  0.5600  0.4296  0.3138  0.2189
       0.8  1.1276  0.9120  0.7265  0.5688  0.4363  0.3187  0.2223
       1.0  1.1746  0.9500  0.7568  0.5925  0.4545  0.3320  0.2315
      </tableData>
    </table>
  </function>
</turbine_engine>
