<?xml version="1.0"?>
<!-- Initial condition of scripts/damage_case_*.xml: the design point, 15,000 ft, Mach 0.6, level,
     wings level, engines running. The script trims from here. -->
<initialize name="damage_case_init">
  <altitude unit="FT"> 15000.0 </altitude>
  <mach> 0.6 </mach>
  <alpha unit="DEG"> 4.0 </alpha>
  <gamma unit="DEG"> 0.0 </gamma>
  <phi unit="DEG"> 0.0 </phi>
  <psi unit="DEG"> 0.0 </psi>
  <beta unit="DEG"> 0.0 </beta>
  <latitude unit="DEG"> 37.1 </latitude>
  <longitude unit="DEG"> -76.4 </longitude>
  <running> -1 </running>
</initialize>
