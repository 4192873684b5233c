<?xml version="1.0"?>
<!--
  Aerosonde small UAV for JSBSim, for 15-30 m/s flight.

  Source: R. W. Beard and T. W. McLain, "Small Unmanned Aircraft: Theory and Practice",
  Princeton University Press, 2012, and the parameter set of its companion code
  (github.com/byu-magicc/mavsim_public, mavsim_python/parameters/aerosonde_parameters.py).

  The model is the book's: lift with the sigmoid stall blend, drag C_Dp + C_L,lin^2 / (pi e AR),
  linear side force and moments, rate derivatives normalised with c/(2V) and b/(2V), forces
  and moments about the CG. The motor and propeller are the book's second-edition model,
  computed in the flight control system and delivered by an electric engine driving a direct
  thruster (see README.md). Positions in JSBSim's structural frame (x aft, y right, z up), in
  metres, everything at the CG at the origin.
-->
<fdm_config name="aerosonde" version="2.0" release="BETA"
            xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
            xsi:noNamespaceSchemaLocation="http://jsbsim.sourceforge.net/JSBSim.xsd">

  <fileheader>
    <author>harness project</author>
    <filecreationdate>2024-01-01</filecreationdate>
    <version>1.0</version>
    <description>Aerosonde small UAV (Beard and McLain 2012 parameters)</description>
    <reference refID="ISBN 978-0-691-14921-9" author="Beard, McLain" title="Small Unmanned Aircraft: Theory and Practice" date="2012"/>
  </fileheader>

  <metrics>
    <wingarea unit="M2"> 0.55 </wingarea>
    <wingspan unit="M"> 2.8956 </wingspan>
    <chord unit="M"> 0.18994 </chord>
    <htailarea unit="M2"> 0.0 </htailarea>
    <htailarm unit="M"> 0.0 </htailarm>
    <vtailarea unit="M2"> 0.0 </vtailarea>
    <vtailarm unit="M"> 0.0 </vtailarm>
    <location name="AERORP" unit="M">
      <x> 0.0 </x>
      <y> 0.0 </y>
      <z> 0.0 </z>
    </location>
    <location name="EYEPOINT" unit="M">
      <x> -0.3 </x>
      <y> 0.0 </y>
      <z> 0.05 </z>
    </location>
    <location name="VRP" unit="M">
      <x> 0.0 </x>
      <y> 0.0 </y>
      <z> 0.0 </z>
    </location>
  </metrics>

  <mass_balance>
    <!-- Jx = 0.8244, Jy = 1.135, Jz = 1.759, Jxz = 0.1204 kg m^2 (1 slug ft^2 = 1.3558179483 kg m^2).
         The inertia tensor's (1,3) element is -Jxz; with JSBSim's default
         negated_crossproduct_inertia="true" that element is what ixz takes. -->
    <ixx unit="SLUG*FT2"> 0.6080462358641778 </ixx>
    <iyy unit="SLUG*FT2"> 0.8371330394296965 </iyy>
    <izz unit="SLUG*FT2"> 1.2973718205787101 </izz>
    <ixy unit="SLUG*FT2"> 0.0 </ixy>
    <ixz unit="SLUG*FT2"> -0.08880248277298278 </ixz>
    <iyz unit="SLUG*FT2"> 0.0 </iyz>
    <!-- 11 kg -->
    <emptywt unit="LBS"> 24.250848840336534 </emptywt>
    <location name="CG" unit="M">
      <x> 0.0 </x>
      <y> 0.0 </y>
      <z> 0.0 </z>
    </location>
  </mass_balance>

  <!-- Tricycle gear and structural contact points; geometry and spring/damper sizing in
       ../README.md (static deflection 3 cm, critical damping on each leg). -->
  <ground_reactions>
    <contact type="BOGEY" name="NOSE_GEAR">
      <location unit="M"> <x> -0.5 </x> <y> 0.0 </y> <z> -0.25 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="N/M"> 495.969 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 54.8636 </damping_coeff>
      <damping_coeff_rebound unit="N/M/SEC"> 54.8636 </damping_coeff_rebound>
      <max_steer unit="DEG"> 0.0 </max_steer>
      <brake_group> NONE </brake_group>
      <retractable> 0 </retractable>
    </contact>
    <contact type="BOGEY" name="LEFT_MAIN">
      <location unit="M"> <x> 0.08 </x> <y> -0.25 </y> <z> -0.25 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="N/M"> 1549.9 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 171.449 </damping_coeff>
      <damping_coeff_rebound unit="N/M/SEC"> 171.449 </damping_coeff_rebound>
      <max_steer unit="DEG"> 0.0 </max_steer>
      <brake_group> LEFT </brake_group>
      <retractable> 0 </retractable>
    </contact>
    <contact type="BOGEY" name="RIGHT_MAIN">
      <location unit="M"> <x> 0.08 </x> <y> 0.25 </y> <z> -0.25 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="N/M"> 1549.9 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 171.449 </damping_coeff>
      <damping_coeff_rebound unit="N/M/SEC"> 171.449 </damping_coeff_rebound>
      <max_steer unit="DEG"> 0.0 </max_steer>
      <brake_group> RIGHT </brake_group>
      <retractable> 0 </retractable>
    </contact>
    <contact type="STRUCTURE" name="NOSE_STRUCT">
      <location unit="M"> <x> -0.6 </x> <y> 0.0 </y> <z> -0.1 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="N/M"> 15499 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 412.903 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="TAIL_STRUCT">
      <location unit="M"> <x> 1.0 </x> <y> 0.0 </y> <z> 0.0 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="N/M"> 15499 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 412.903 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="LEFT_WING_TIP">
      <location unit="M"> <x> 0.0 </x> <y> -1.45 </y> <z> 0.05 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="N/M"> 15499 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 412.903 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="RIGHT_WING_TIP">
      <location unit="M"> <x> 0.0 </x> <y> 1.45 </y> <z> 0.05 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="N/M"> 15499 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 412.903 </damping_coeff>
    </contact>
  </ground_reactions>

  <propulsion>
    <engine file="aerosonde_motor">
      <feed>0</feed>
      <thruster file="aerosonde_direct">
        <location unit="M">
          <x> 0.0 </x>
          <y> 0.0 </y>
          <z> 0.0 </z>
        </location>
        <orient unit="DEG">
          <roll> 0.0 </roll>
          <pitch> 0.0 </pitch>
          <yaw> 0.0 </yaw>
        </orient>
      </thruster>
    </engine>
    <tank type="FUEL">
      <location unit="M">
        <x> 0.0 </x>
        <y> 0.0 </y>
        <z> 0.0 </z>
      </location>
      <capacity unit="KG"> 0.0 </capacity>
      <contents unit="KG"> 0.0 </contents>
    </tank>
  </propulsion>

  <flight_control name="Aerosonde FCS">
    <channel name="Pitch">
      <summer name="Pitch Trim Sum">
        <input>fcs/elevator-cmd-norm</input>
        <input>fcs/pitch-trim-cmd-norm</input>
        <clipto>
          <min>-1</min>
          <max>1</max>
        </clipto>
        <output>fcs/pitch-trim-sum</output>
      </summer>
      <!-- delta_e, positive trailing edge down (nose down), +-45 deg: the book's C_m0 and
           C_malpha need about -33 deg to trim at 15 m/s. -->
      <aerosurface_scale name="Elevator Control">
        <input>fcs/pitch-trim-sum</input>
        <domain>
          <min>-1</min>
          <max>1</max>
        </domain>
        <range>
          <min>-0.7853981633974483</min>
          <max>0.7853981633974483</max>
        </range>
        <output>fcs/elevator-pos-rad</output>
      </aerosurface_scale>
      <pure_gain name="Elevator Normalized">
        <input>fcs/pitch-trim-sum</input>
        <gain>1.0</gain>
        <output>fcs/elevator-pos-norm</output>
      </pure_gain>
    </channel>

    <channel name="Roll">
      <summer name="Roll Trim Sum">
        <input>fcs/aileron-cmd-norm</input>
        <input>fcs/roll-trim-cmd-norm</input>
        <clipto>
          <min>-1</min>
          <max>1</max>
        </clipto>
        <output>fcs/roll-trim-sum</output>
      </summer>
      <!-- Beard and McLain's delta_a (positive rolls right) is the left aileron, as in JSBSim's
           stock models: +1 -> +30 deg. The right aileron is its mirror. -->
      <aerosurface_scale name="Left Aileron Control">
        <input>fcs/roll-trim-sum</input>
        <domain>
          <min>-1</min>
          <max>1</max>
        </domain>
        <range>
          <min>-0.5235987755982988</min>
          <max>0.5235987755982988</max>
        </range>
        <output>fcs/left-aileron-pos-rad</output>
      </aerosurface_scale>
      <aerosurface_scale name="Right Aileron Control">
        <input>-fcs/roll-trim-sum</input>
        <domain>
          <min>-1</min>
          <max>1</max>
        </domain>
        <range>
          <min>-0.5235987755982988</min>
          <max>0.5235987755982988</max>
        </range>
        <output>fcs/right-aileron-pos-rad</output>
      </aerosurface_scale>
      <pure_gain name="Left Aileron Normalized">
        <input>fcs/roll-trim-sum</input>
        <gain>1.0</gain>
        <output>fcs/left-aileron-pos-norm</output>
      </pure_gain>
      <pure_gain name="Right Aileron Normalized">
        <input>fcs/roll-trim-sum</input>
        <gain>-1.0</gain>
        <output>fcs/right-aileron-pos-norm</output>
      </pure_gain>
    </channel>

    <channel name="Yaw">
      <summer name="Rudder Command Sum">
        <input>fcs/rudder-cmd-norm</input>
        <input>fcs/yaw-trim-cmd-norm</input>
        <clipto>
          <min>-1</min>
          <max>1</max>
        </clipto>
        <output>fcs/rudder-command-sum</output>
      </summer>
      <!-- delta_r, +1 -> +30 deg: nose left, as JSBSim's 737 -->
      <aerosurface_scale name="Rudder Control">
        <input>fcs/rudder-command-sum</input>
        <domain>
          <min>-1</min>
          <max>1</max>
        </domain>
        <range>
          <min>-0.5235987755982988</min>
          <max>0.5235987755982988</max>
        </range>
        <output>fcs/rudder-pos-rad</output>
      </aerosurface_scale>
      <pure_gain name="Rudder Normalized">
        <input>fcs/rudder-command-sum</input>
        <gain>1.0</gain>
        <output>fcs/rudder-pos-norm</output>
      </pure_gain>
    </channel>

    <!-- Motor and propeller (Beard and McLain, 2nd-edition model): input voltage
         V_in = 44.4 V * delta_t (12 cells), propeller speed Omega from the torque balance
         a Omega^2 + b Omega + c = 0, thrust T = rho (Omega/2pi)^2 D^4 C_T(J), J = 2 pi V_a / (Omega D),
         written out as rho (K_T0 Omega^2 + K_T1 V_a Omega + K_T2 V_a^2). D = 20 in, K_V = 145 rpm/V,
         K_Q = 0.0658588 V s/rad, R = 0.042 ohm, i0 = 1.5 A. SI inside the channel. -->
    <channel name="Throttle">
      <pure_gain name="Throttle Setting">
        <input>fcs/throttle-cmd-norm[0]</input>
        <gain>1.0</gain>
        <clipto>
          <min>0</min>
          <max>1</max>
        </clipto>
        <output>fcs/throttle-setting-norm[0]</output>
      </pure_gain>
      <fcs_function name="Air Density SI">
        <function>
          <product>
            <value>515.3788183931961</value>
            <property>atmosphere/rho-slugs_ft3</property>
          </product>
        </function>
        <output>fcs/prop/rho-kgm3</output>
      </fcs_function>
      <fcs_function name="Airspeed SI">
        <function>
          <product>
            <value>0.3048</value>
            <property>velocities/vt-fps</property>
          </product>
        </function>
        <output>fcs/prop/va-mps</output>
      </fcs_function>
      <fcs_function name="Torque Balance b">
        <function>
          <sum>
            <product>
              <value>5.267825369703993e-05</value>
              <property>fcs/prop/rho-kgm3</property>
              <property>fcs/prop/va-mps</property>
            </product>
            <value>0.10326602715373306</value>
          </sum>
        </function>
        <output>fcs/prop/b</output>
      </fcs_function>
      <fcs_function name="Torque Balance c">
        <function>
          <sum>
            <product>
              <value>-0.0021814459596799997</value>
              <property>fcs/prop/rho-kgm3</property>
              <pow>
                <property>fcs/prop/va-mps</property>
                <value>2</value>
              </pow>
            </product>
            <product>
              <value>-69.62048742147934</value>
              <property>fcs/throttle-setting-norm[0]</property>
            </product>
            <value>0.09878582674669366</value>
          </sum>
        </function>
        <output>fcs/prop/c</output>
      </fcs_function>
      <fcs_function name="Propeller Speed">
        <function>
          <description>Omega = (sqrt(b^2 - 4 a c) - b) / (2 a), a = 4.48188e-6 rho [rad/s], not below 0</description>
          <max>
            <value>0.0</value>
            <quotient>
              <difference>
                <pow>
                  <max>
                    <value>0.0</value>
                    <difference>
                      <pow>
                        <property>fcs/prop/b</property>
                        <value>2</value>
                      </pow>
                      <product>
                        <value>1.792753193907622e-05</value>
                        <property>fcs/prop/rho-kgm3</property>
                        <property>fcs/prop/c</property>
                      </product>
                    </difference>
                  </max>
                  <value>0.5</value>
                </pow>
                <property>fcs/prop/b</property>
              </difference>
              <product>
                <value>8.96376596953811e-06</value>
                <property>fcs/prop/rho-kgm3</property>
              </product>
            </quotient>
          </max>
        </function>
        <output>fcs/prop/omega-rad_sec</output>
      </fcs_function>
      <fcs_function name="Propeller Thrust">
        <function>
          <product>
            <property>fcs/prop/rho-kgm3</property>
            <sum>
              <product>
                <value>0.0001578453316288675</value>
                <pow>
                  <property>fcs/prop/omega-rad_sec</property>
                  <value>2</value>
                </pow>
              </product>
              <product>
                <value>-0.001261059923893397</value>
                <property>fcs/prop/va-mps</property>
                <property>fcs/prop/omega-rad_sec</property>
              </product>
              <product>
                <value>-0.0278451056</value>
                <pow>
                  <property>fcs/prop/va-mps</property>
                  <value>2</value>
                </pow>
              </product>
            </sum>
          </product>
        </function>
        <output>fcs/prop/thrust-n</output>
      </fcs_function>
      <!-- The engine's input: thrust as a fraction of 100 N (Engines/aerosonde_motor.xml). -->
      <pure_gain name="Thrust Fraction">
        <input>fcs/prop/thrust-n</input>
        <gain>0.01</gain>
        <output>fcs/throttle-pos-norm[0]</output>
      </pure_gain>
    </channel>
  </flight_control>

  <aerodynamics>
    <alphalimits unit="DEG">
      <min>-10</min>
      <max>25</max>
    </alphalimits>

    <function name="aero/ae/sigma">
      <description>Stall blend (1 + e^-M(a-a0) + e^M(a+a0)) / ((1 + e^-M(a-a0))(1 + e^M(a+a0))), M = 50, a0 = 0.47 rad</description>
      <quotient>
        <sum>
          <value>1.0</value>
          <exp>
            <product>
              <value>-50.0</value>
              <difference>
                <property>aero/alpha-rad</property>
                <value>0.47</value>
              </difference>
            </product>
          </exp>
          <exp>
            <product>
              <value>50.0</value>
              <sum>
                <property>aero/alpha-rad</property>
                <value>0.47</value>
              </sum>
            </product>
          </exp>
        </sum>
        <product>
          <sum>
            <value>1.0</value>
            <exp>
              <product>
                <value>-50.0</value>
                <difference>
                  <property>aero/alpha-rad</property>
                  <value>0.47</value>
                </difference>
              </product>
            </exp>
          </sum>
          <sum>
            <value>1.0</value>
            <exp>
              <product>
                <value>50.0</value>
                <sum>
                  <property>aero/alpha-rad</property>
                  <value>0.47</value>
                </sum>
              </product>
            </exp>
          </sum>
        </product>
      </quotient>
    </function>

    <function name="aero/ae/CL-lin">
      <description>Attached-flow lift C_L0 + C_La alpha</description>
      <sum>
        <value>0.23</value>
        <product>
          <value>5.61</value>
          <property>aero/alpha-rad</property>
        </product>
      </sum>
    </function>

    <function name="aero/ae/CL">
      <description>(1 - sigma) C_L,lin + sigma 2 sign(a) sin^2 a cos a + C_Lq c/(2V) q + C_Lde de</description>
      <sum>
        <product>
          <difference>
            <value>1.0</value>
            <property>aero/ae/sigma</property>
          </difference>
          <property>aero/ae/CL-lin</property>
        </product>
        <product>
          <value>2.0</value>
          <property>aero/ae/sigma</property>
          <abs>
            <sin>
              <property>aero/alpha-rad</property>
            </sin>
          </abs>
          <sin>
            <property>aero/alpha-rad</property>
          </sin>
          <cos>
            <property>aero/alpha-rad</property>
          </cos>
        </product>
        <product>
          <value>7.95</value>
          <property>aero/ci2vel</property>
          <property>velocities/q-aero-rad_sec</property>
        </product>
        <product>
          <value>0.13</value>
          <property>fcs/elevator-pos-rad</property>
        </product>
      </sum>
    </function>

    <function name="aero/ae/CD">
      <description>C_Dp + C_L,lin^2 / (pi e AR) + C_Dq c/(2V) q (C_Dq = 0) + C_Dde de</description>
      <sum>
        <value>0.043</value>
        <quotient>
          <pow>
            <property>aero/ae/CL-lin</property>
            <value>2</value>
          </pow>
          <value>43.102933516479794</value>
        </quotient>
        <product>
          <value>0.0135</value>
          <property>fcs/elevator-pos-rad</property>
        </product>
      </sum>
    </function>

    <axis name="X" frame="STABILITY">
      <function name="aero/force/drag-lbs">
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/ae/CD</property>
        </product>
      </function>
    </axis>

    <axis name="Y" frame="STABILITY">
      <function name="aero/force/side-lbs">
        <description>C_Yb beta + C_Yda da + C_Ydr dr (C_Y0 = C_Yp = C_Yr = 0)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <sum>
            <product>
              <value>-0.98</value>
              <property>aero/beta-rad</property>
            </product>
            <product>
              <value>0.075</value>
              <property>fcs/left-aileron-pos-rad</property>
            </product>
            <product>
              <value>0.19</value>
              <property>fcs/rudder-pos-rad</property>
            </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="Z" frame="STABILITY">
      <function name="aero/force/lift-lbs">
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/ae/CL</property>
        </product>
      </function>
    </axis>

    <axis name="ROLL">
      <function name="aero/moment/roll-lbsft">
        <description>b qbar S (C_lb beta + C_lp b/(2V) p + C_lr b/(2V) r + C_lda da + C_ldr dr)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <sum>
            <product>
              <value>-0.13</value>
              <property>aero/beta-rad</property>
            </product>
            <product>
              <value>-0.51</value>
              <property>aero/bi2vel</property>
              <property>velocities/p-aero-rad_sec</property>
            </product>
            <product>
              <value>0.25</value>
              <property>aero/bi2vel</property>
              <property>velocities/r-aero-rad_sec</property>
            </product>
            <product>
              <value>0.17</value>
              <property>fcs/left-aileron-pos-rad</property>
            </product>
            <product>
              <value>0.0024</value>
              <property>fcs/rudder-pos-rad</property>
            </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="PITCH">
      <function name="aero/moment/pitch-lbsft">
        <description>c qbar S (C_m0 + C_ma alpha + C_mq c/(2V) q + C_mde de)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <sum>
            <value>0.0135</value>
            <product>
              <value>-2.74</value>
              <property>aero/alpha-rad</property>
            </product>
            <product>
              <value>-38.21</value>
              <property>aero/ci2vel</property>
              <property>velocities/q-aero-rad_sec</property>
            </product>
            <product>
              <value>-0.99</value>
              <property>fcs/elevator-pos-rad</property>
            </product>
          </sum>
        </product>
      </function>
    </axis>

    <axis name="YAW">
      <function name="aero/moment/yaw-lbsft">
        <description>b qbar S (C_nb beta + C_np b/(2V) p + C_nr b/(2V) r + C_nda da + C_ndr dr)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/bw-ft</property>
          <sum>
            <product>
              <value>0.073</value>
              <property>aero/beta-rad</property>
            </product>
            <product>
              <value>0.069</value>
              <property>aero/bi2vel</property>
              <property>velocities/p-aero-rad_sec</property>
            </product>
            <product>
              <value>-0.095</value>
              <property>aero/bi2vel</property>
              <property>velocities/r-aero-rad_sec</property>
            </product>
            <product>
              <value>-0.011</value>
              <property>fcs/left-aileron-pos-rad</property>
            </product>
            <product>
              <value>-0.069</value>
              <property>fcs/rudder-pos-rad</property>
            </product>
          </sum>
        </product>
      </function>
    </axis>
  </aerodynamics>

</fdm_config>
