<?xml version="1.0"?>
<!--
  Aerosonde motor and propeller as a thrust source: JSBSim's electric engine delivers
  power * throttle-pos-norm without lag, and the <direct> thruster turns that power, in
  ft*lbf/s, into the same number of lbf (1 hp = 745.7 W = 550 ft*lbf/s). The flight control
  system of aerosonde.xml computes the thrust of the Beard & McLain motor/propeller model and
  writes throttle-pos-norm[0] = thrust / 100 N, so the power below is 100 N of thrust:
    100 N = 22.4808943 lbf  ->  22.4808943 * 745.7 / 550 W = 30.4800052 W
-->
<electric_engine name="aerosonde_motor">
  <power unit="WATTS"> 30.480005248991656 </power>
</electric_engine>
