<?xml version="1.0"?>
<!--
  RCAM engine: thrust F = delta_th * m * g, delta_th in radians (GARTEUR RCAM, Magni et al. 1997).

  JSBSim's electric engine turns fcs/throttle-pos-norm[i] into power linearly and without lag,
  P = power * throttle-pos-norm, and a <direct> thruster turns that power, in ft*lbf/s, into the
  same number of lbf of thrust (JSBSim uses 1 hp = 745.7 W = 550 ft*lbf/s).
  The RCAM flight control system writes throttle-pos-norm[i] = delta_th / 10 deg, so the power
  below is the thrust at delta_th = 10 deg:
    F(10 deg) = 120000 kg * 9.81 m/s^2 * 0.174532925 rad = 205458.96 N = 46189.2813 lbf
    power     = 46189.2813 * 745.7 / 550 W = 62624.2674 W
-->
<electric_engine name="rcam_engine">
  <power unit="WATTS"> 62624.26741383329 </power>
</electric_engine>
