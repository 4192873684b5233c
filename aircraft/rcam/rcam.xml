<?xml version="1.0"?>
<!--
  GARTEUR Research Civil Aircraft Model (RCAM) for JSBSim.

  Source: Magni, Bennani & Terlouw (eds.), "Robust Flight Control: A Design Challenge",
  GARTEUR report TP-088-3, 1997 (model pp. 6-20, constants p. 9, inertia p. 12, control
  limits p. 20); the plant of the thesis's chapter 3, eqs. (1)-(10).

  Frames and units: positions in JSBSim's structural frame, which is the report's F_M frame
  (origin at the leading edge of the mean aerodynamic chord, x aft, y right, z up), in metres.
  Forces are written in stability axes (X drag positive aft, Y side force positive right,
  Z lift positive up; JSBSim negates X and Z itself), moments in body axes about the
  aerodynamic reference point (the report's aerodynamic centre), JSBSim transfers both to the
  CG. Every moment coefficient of the RCAM is normalised by the mean chord, roll and yaw too.

  Controls and properties are documented in README.md next to this file.
-->
<fdm_config name="rcam" version="2.0" release="BETA"
            xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"
            xsi:noNamespaceSchemaLocation="http://jsbsim.sourceforge.net/JSBSim.xsd">

  <fileheader>
    <author>harness project</author>
    <filecreationdate>2024-01-01</filecreationdate>
    <version>1.0</version>
    <description>GARTEUR RCAM twin-engine transport (Magni, Bennani and Terlouw 1997)</description>
    <reference refID="GARTEUR/TP-088-3" author="Magni, Bennani, Terlouw" title="Robust Flight Control: A Design Challenge" date="1997"/>
  </fileheader>

  <metrics>
    <wingarea unit="M2"> 260.0 </wingarea>
    <!-- The RCAM gives no span and uses none: S / cbar, for completeness only. -->
    <wingspan unit="M"> 39.3939393939394 </wingspan>
    <chord unit="M"> 6.6 </chord>
    <htailarea unit="M2"> 64.0 </htailarea>
    <htailarm unit="M"> 24.8 </htailarm>
    <vtailarea unit="M2"> 0.0 </vtailarea>
    <vtailarm unit="M"> 0.0 </vtailarm>
    <!-- Aerodynamic centre X_ac = 0.12 cbar, Y_ac = 0, Z_ac = 0 -->
    <location name="AERORP" unit="M">
      <x> 0.792 </x>
      <y> 0.0 </y>
      <z> 0.0 </z>
    </location>
    <location name="EYEPOINT" unit="M">
      <x> -20.0 </x>
      <y> 0.0 </y>
      <z> 1.5 </z>
    </location>
    <!-- The visual reference point at the CG: reported positions are the CG's. -->
    <location name="VRP" unit="M">
      <x> 1.518 </x>
      <y> 0.0 </y>
      <z> 0.66 </z>
    </location>
  </metrics>

  <mass_balance>
    <!-- I_b = m [[40.07, 0, -2.0923], [0, 64, 0], [-2.0923, 0, 99.92]] kg m^2, m = 120000 kg,
         converted with 1 slug ft^2 = 1.3558179483314 kg m^2. With JSBSim's default
         negated_crossproduct_inertia="true" the ixz entered is the (1,3) element of the
         inertia tensor, -2.0923 m, i.e. the negated product of inertia. -->
    <ixx unit="SLUG*FT2"> 3546493.8385848035 </ixx>
    <iyy unit="SLUG*FT2"> 5664477.306449399 </iyy>
    <izz unit="SLUG*FT2"> 8843665.194694124 </izz>
    <ixy unit="SLUG*FT2"> 0.0 </ixy>
    <ixz unit="SLUG*FT2"> -185184.1541919387 </ixz>
    <iyz unit="SLUG*FT2"> 0.0 </iyz>
    <!-- 120000 kg = 264554.7146 lbm (1 lbm = 0.45359237 kg) -->
    <emptywt unit="LBS"> 264554.7146218531 </emptywt>
    <!-- X_cg = 0.23 cbar, Y_cg = 0, Z_cg = 0.10 cbar -->
    <location name="CG" unit="M">
      <x> 1.518 </x>
      <y> 0.0 </y>
      <z> 0.66 </z>
    </location>
  </mass_balance>

  <!-- Tricycle gear and structural contact points; geometry and spring/damper sizing in
       ../README.md (static deflection 5 cm, critical damping on each leg). -->
  <ground_reactions>
    <contact type="BOGEY" name="NOSE_GEAR">
      <location unit="M"> <x> -14.0 </x> <y> 0.0 </y> <z> -3.34 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="N/M"> 2.3016e+06 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 328688 </damping_coeff>
      <damping_coeff_rebound unit="N/M/SEC"> 328688 </damping_coeff_rebound>
      <max_steer unit="DEG"> 0.0 </max_steer>
      <brake_group> NONE </brake_group>
      <retractable> 0 </retractable>
    </contact>
    <contact type="BOGEY" name="LEFT_MAIN">
      <location unit="M"> <x> 3.2 </x> <y> -4.7 </y> <z> -3.34 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="N/M"> 1.06172e+07 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 1.51623e+06 </damping_coeff>
      <damping_coeff_rebound unit="N/M/SEC"> 1.51623e+06 </damping_coeff_rebound>
      <max_steer unit="DEG"> 0.0 </max_steer>
      <brake_group> LEFT </brake_group>
      <retractable> 0 </retractable>
    </contact>
    <contact type="BOGEY" name="RIGHT_MAIN">
      <location unit="M"> <x> 3.2 </x> <y> 4.7 </y> <z> -3.34 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <rolling_friction> 0.02 </rolling_friction>
      <spring_coeff unit="N/M"> 1.06172e+07 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 1.51623e+06 </damping_coeff>
      <damping_coeff_rebound unit="N/M/SEC"> 1.51623e+06 </damping_coeff_rebound>
      <max_steer unit="DEG"> 0.0 </max_steer>
      <brake_group> RIGHT </brake_group>
      <retractable> 0 </retractable>
    </contact>
    <contact type="STRUCTURE" name="NOSE_STRUCT">
      <location unit="M"> <x> -22.0 </x> <y> 0.0 </y> <z> -1.5 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="N/M"> 1.06172e+08 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 3.5694e+06 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="TAIL_STRUCT">
      <location unit="M"> <x> 28.0 </x> <y> 0.0 </y> <z> 1.0 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="N/M"> 1.06172e+08 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 3.5694e+06 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="LEFT_WING_TIP">
      <location unit="M"> <x> 2.0 </x> <y> -19.7 </y> <z> 1.0 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="N/M"> 1.06172e+08 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 3.5694e+06 </damping_coeff>
    </contact>
    <contact type="STRUCTURE" name="RIGHT_WING_TIP">
      <location unit="M"> <x> 2.0 </x> <y> 19.7 </y> <z> 1.0 </z> </location>
      <static_friction> 0.8 </static_friction>
      <dynamic_friction> 0.5 </dynamic_friction>
      <spring_coeff unit="N/M"> 1.06172e+08 </spring_coeff>
      <damping_coeff unit="N/M/SEC"> 3.5694e+06 </damping_coeff>
    </contact>
  </ground_reactions>

  <propulsion>
    <!-- Thrust delta_th * m * g along body x (see Engines/rcam_engine.xml). Engine 1 left,
         engine 2 right, at (0, -/+7.94, -1.9) m in F_M. -->
    <engine file="rcam_engine">
      <feed>0</feed>
      <thruster file="rcam_direct">
        <location unit="M">
          <x> 0.0 </x>
          <y> -7.94 </y>
          <z> -1.9 </z>
        </location>
        <orient unit="DEG">
          <roll> 0.0 </roll>
          <pitch> 0.0 </pitch>
          <yaw> 0.0 </yaw>
        </orient>
      </thruster>
    </engine>
    <engine file="rcam_engine">
      <feed>0</feed>
      <thruster file="rcam_direct">
        <location unit="M">
          <x> 0.0 </x>
          <y> 7.94 </y>
          <z> -1.9 </z>
        </location>
        <orient unit="DEG">
          <roll> 0.0 </roll>
          <pitch> 0.0 </pitch>
          <yaw> 0.0 </yaw>
        </orient>
      </thruster>
    </engine>
    <!-- An empty tank: the electric engines burn nothing, JSBSim wants a feed. -->
    <tank type="FUEL">
      <location unit="M">
        <x> 1.518 </x>
        <y> 0.0 </y>
        <z> 0.66 </z>
      </location>
      <capacity unit="KG"> 0.0 </capacity>
      <contents unit="KG"> 0.0 </contents>
    </tank>
  </propulsion>

  <flight_control name="RCAM FCS">
    <!-- Direct throttle commands in radians, used when fcs/throttle-cmd-rad-enable is 1. -->
    <property value="0">fcs/throttle-cmd-rad-enable</property>
    <property value="0.008726646259971648">fcs/throttle-cmd-rad[0]</property>
    <property value="0.008726646259971648">fcs/throttle-cmd-rad[1]</property>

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
      <!-- Tailplane delta_T, positive trailing edge down (nose down): -1 -> -25 deg,
           0 -> 0, +1 -> +10 deg. -->
      <aerosurface_scale name="Elevator Control">
        <input>fcs/pitch-trim-sum</input>
        <domain>
          <min>-1</min>
          <max>1</max>
        </domain>
        <range>
          <min>-0.4363323129985824</min>
          <max>0.17453292519943295</max>
        </range>
        <output>fcs/elevator-pos-rad</output>
      </aerosurface_scale>
      <aerosurface_scale name="Elevator Normalized">
        <input>fcs/elevator-pos-rad</input>
        <domain>
          <min>-0.4363323129985824</min>
          <max>0.17453292519943295</max>
        </domain>
        <range>
          <min>-1</min>
          <max>1</max>
        </range>
        <output>fcs/elevator-pos-norm</output>
      </aerosurface_scale>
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
      <!-- RCAM delta_A (positive rolls left) is the right aileron, trailing edge down
           positive: +1 (roll right) -> delta_A = -25 deg. -->
      <aerosurface_scale name="Right Aileron Control">
        <input>-fcs/roll-trim-sum</input>
        <domain>
          <min>-1</min>
          <max>1</max>
        </domain>
        <range>
          <min>-0.4363323129985824</min>
          <max>0.4363323129985824</max>
        </range>
        <output>fcs/right-aileron-pos-rad</output>
      </aerosurface_scale>
      <!-- Its mirror, -delta_A, as in JSBSim's stock models (positive rolls right). -->
      <aerosurface_scale name="Left Aileron Control">
        <input>fcs/roll-trim-sum</input>
        <domain>
          <min>-1</min>
          <max>1</max>
        </domain>
        <range>
          <min>-0.4363323129985824</min>
          <max>0.4363323129985824</max>
        </range>
        <output>fcs/left-aileron-pos-rad</output>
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
      <!-- delta_R = +30 deg at +1, as JSBSim's 737 (positive: nose left, side force right). -->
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

    <channel name="Throttle">
      <!-- delta_th from the normalised command: 0 -> 0.5 deg, 1 -> 10 deg. -->
      <fcs_function name="Throttle 0 From Norm">
        <function>
          <sum>
            <value>0.008726646259971648</value>
            <product>
              <value>0.16580627893946132</value>
              <property>fcs/throttle-cmd-norm[0]</property>
            </product>
          </sum>
        </function>
        <output>fcs/throttle-norm-rad[0]</output>
      </fcs_function>
      <fcs_function name="Throttle 1 From Norm">
        <function>
          <sum>
            <value>0.008726646259971648</value>
            <product>
              <value>0.16580627893946132</value>
              <property>fcs/throttle-cmd-norm[1]</property>
            </product>
          </sum>
        </function>
        <output>fcs/throttle-norm-rad[1]</output>
      </fcs_function>
      <switch name="Throttle 0 Select">
        <default value="fcs/throttle-norm-rad[0]"/>
        <test value="fcs/throttle-cmd-rad[0]">
          fcs/throttle-cmd-rad-enable GE 0.5
        </test>
        <output>fcs/throttle-sel-rad[0]</output>
      </switch>
      <switch name="Throttle 1 Select">
        <default value="fcs/throttle-norm-rad[1]"/>
        <test value="fcs/throttle-cmd-rad[1]">
          fcs/throttle-cmd-rad-enable GE 0.5
        </test>
        <output>fcs/throttle-sel-rad[1]</output>
      </switch>
      <!-- Each throttle limited to 0.5 deg ... 10 deg. -->
      <pure_gain name="Throttle 0 Position">
        <input>fcs/throttle-sel-rad[0]</input>
        <gain>1.0</gain>
        <clipto>
          <min>0.008726646259971648</min>
          <max>0.17453292519943295</max>
        </clipto>
        <output>fcs/throttle-pos-rad[0]</output>
      </pure_gain>
      <pure_gain name="Throttle 1 Position">
        <input>fcs/throttle-sel-rad[1]</input>
        <gain>1.0</gain>
        <clipto>
          <min>0.008726646259971648</min>
          <max>0.17453292519943295</max>
        </clipto>
        <output>fcs/throttle-pos-rad[1]</output>
      </pure_gain>
      <!-- The engine's input: delta_th as a fraction of its 10 deg maximum. -->
      <pure_gain name="Throttle 0 Engine">
        <input>fcs/throttle-pos-rad[0]</input>
        <gain>5.729577951308232</gain>
        <output>fcs/throttle-pos-norm[0]</output>
      </pure_gain>
      <pure_gain name="Throttle 1 Engine">
        <input>fcs/throttle-pos-rad[1]</input>
        <gain>5.729577951308232</gain>
        <output>fcs/throttle-pos-norm[1]</output>
      </pure_gain>
    </channel>
  </flight_control>

  <aerodynamics>
    <!-- Trim searches alpha in this range; the high-speed trims need negative alpha. -->
    <alphalimits unit="DEG">
      <min>-20</min>
      <max>20</max>
    </alphalimits>

    <!-- Helper functions (alpha, beta, delta in rad; rates in rad/s). -->
    <function name="aero/rcam/cbar-over-v-s">
      <description>cbar / V_a [s] (JSBSim's ci2vel is cbar / (2 V_a), zero below 0.05 ft/s)</description>
      <product>
        <value>2.0</value>
        <property>aero/ci2vel</property>
      </product>
    </function>

    <function name="aero/rcam/epsilon-rad">
      <description>Downwash eps = 0.25 (alpha - alpha_L0), alpha_L0 = -11.5 deg</description>
      <product>
        <value>0.25</value>
        <sum>
          <property>aero/alpha-rad</property>
          <value>0.2007128639793479</value>
        </sum>
      </product>
    </function>

    <function name="aero/rcam/CL-wb">
      <description>Wing-body lift: 5.5 (alpha - alpha_L0) up to 14.5 deg, then the cubic</description>
      <ifthen>
        <le>
          <property>aero/alpha-rad</property>
          <value>0.2530727415391778</value>
        </le>
        <product>
          <value>5.5</value>
          <sum>
            <property>aero/alpha-rad</property>
            <value>0.2007128639793479</value>
          </sum>
        </product>
        <sum>
          <product>
            <value>-768.5</value>
            <pow>
              <property>aero/alpha-rad</property>
              <value>3</value>
            </pow>
          </product>
          <product>
            <value>609.2</value>
            <pow>
              <property>aero/alpha-rad</property>
              <value>2</value>
            </pow>
          </product>
          <product>
            <value>-155.2</value>
            <property>aero/alpha-rad</property>
          </product>
          <value>15.212</value>
        </sum>
      </ifthen>
    </function>

    <function name="aero/rcam/alpha-t-rad">
      <description>Tail angle of attack alpha - eps + delta_T + 1.3 q l_t / V_a</description>
      <sum>
        <property>aero/alpha-rad</property>
        <product>
          <value>-1.0</value>
          <property>aero/rcam/epsilon-rad</property>
        </product>
        <property>fcs/elevator-pos-rad</property>
        <product>
          <!-- 1.3 * l_t / cbar = 1.3 * 24.8 / 6.6 -->
          <value>4.884848484848485</value>
          <property>velocities/q-aero-rad_sec</property>
          <property>aero/rcam/cbar-over-v-s</property>
        </product>
      </sum>
    </function>

    <function name="aero/rcam/CL-t">
      <description>Tail lift referred to S: 3.1 (S_t / S) alpha_t</description>
      <product>
        <value>0.7630769230769231</value>
        <property>aero/rcam/alpha-t-rad</property>
      </product>
    </function>

    <function name="aero/rcam/CL">
      <description>Total lift coefficient C_L = C_L,wb + C_L,t</description>
      <sum>
        <property>aero/rcam/CL-wb</property>
        <property>aero/rcam/CL-t</property>
      </sum>
    </function>

    <function name="aero/rcam/CD">
      <description>Drag coefficient 0.13 + 0.07 (5.5 alpha + 0.654)^2</description>
      <sum>
        <value>0.13</value>
        <product>
          <value>0.07</value>
          <pow>
            <sum>
              <product>
                <value>5.5</value>
                <property>aero/alpha-rad</property>
              </product>
              <value>0.654</value>
            </sum>
            <value>2</value>
          </pow>
        </product>
      </sum>
    </function>

    <function name="aero/rcam/CY">
      <description>Side force coefficient -1.6 beta + 0.24 delta_R</description>
      <sum>
        <product>
          <value>-1.6</value>
          <property>aero/beta-rad</property>
        </product>
        <product>
          <value>0.24</value>
          <property>fcs/rudder-pos-rad</property>
        </product>
      </sum>
    </function>

    <function name="aero/rcam/Cl">
      <description>Rolling moment about the AC (by cbar): -1.4 beta + cbar/V (-11 p + 5 r) - 0.6 delta_A + 0.22 delta_R</description>
      <sum>
        <product>
          <value>-1.4</value>
          <property>aero/beta-rad</property>
        </product>
        <product>
          <property>aero/rcam/cbar-over-v-s</property>
          <sum>
            <product>
              <value>-11.0</value>
              <property>velocities/p-aero-rad_sec</property>
            </product>
            <product>
              <value>5.0</value>
              <property>velocities/r-aero-rad_sec</property>
            </product>
          </sum>
        </product>
        <product>
          <value>-0.6</value>
          <property>fcs/right-aileron-pos-rad</property>
        </product>
        <product>
          <value>0.22</value>
          <property>fcs/rudder-pos-rad</property>
        </product>
      </sum>
    </function>

    <function name="aero/rcam/Cm">
      <description>Pitching moment about the AC: -0.59 - 3.1 (S_t l_t / S cbar)(alpha - eps) - 4.03 (S_t l_t^2 / S cbar^2)(cbar/V) q - 3.1 (S_t l_t / S cbar) delta_T</description>
      <sum>
        <value>-0.59</value>
        <product>
          <!-- -3.1 * 64 * 24.8 / (260 * 6.6) -->
          <value>-2.8673193473193477</value>
          <sum>
            <property>aero/alpha-rad</property>
            <product>
              <value>-1.0</value>
              <property>aero/rcam/epsilon-rad</property>
            </product>
          </sum>
        </product>
        <product>
          <!-- -4.03 * 64 * 24.8^2 / (260 * 6.6^2) -->
          <value>-14.006420569329663</value>
          <property>aero/rcam/cbar-over-v-s</property>
          <property>velocities/q-aero-rad_sec</property>
        </product>
        <product>
          <value>-2.8673193473193477</value>
          <property>fcs/elevator-pos-rad</property>
        </product>
      </sum>
    </function>

    <function name="aero/rcam/Cn">
      <description>Yawing moment about the AC (by cbar): (1 - alpha 180 / (15 pi)) beta + cbar/V (1.7 p - 11.5 r) - 0.63 delta_R</description>
      <sum>
        <product>
          <sum>
            <value>1.0</value>
            <product>
              <value>-3.8197186342054885</value>
              <property>aero/alpha-rad</property>
            </product>
          </sum>
          <property>aero/beta-rad</property>
        </product>
        <product>
          <property>aero/rcam/cbar-over-v-s</property>
          <sum>
            <product>
              <value>1.7</value>
              <property>velocities/p-aero-rad_sec</property>
            </product>
            <product>
              <value>-11.5</value>
              <property>velocities/r-aero-rad_sec</property>
            </product>
          </sum>
        </product>
        <product>
          <value>-0.63</value>
          <property>fcs/rudder-pos-rad</property>
        </product>
      </sum>
    </function>

    <!-- Forces in stability axes: X = drag (positive aft), Z = lift (positive up). -->
    <axis name="X" frame="STABILITY">
      <function name="aero/force/drag-lbs">
        <description>Drag C_D qbar S</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/rcam/CD</property>
        </product>
      </function>
    </axis>

    <axis name="Y" frame="STABILITY">
      <function name="aero/force/side-lbs">
        <description>Side force C_Y qbar S (positive right)</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/rcam/CY</property>
        </product>
      </function>
    </axis>

    <axis name="Z" frame="STABILITY">
      <function name="aero/force/lift-lbs">
        <description>Lift C_L qbar S</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>aero/rcam/CL</property>
        </product>
      </function>
    </axis>

    <!-- Moments in body axes about the AERORP (the aerodynamic centre), all by cbar. -->
    <axis name="ROLL">
      <function name="aero/moment/roll-lbsft">
        <description>Rolling moment C_l qbar S cbar</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <property>aero/rcam/Cl</property>
        </product>
      </function>
    </axis>

    <axis name="PITCH">
      <function name="aero/moment/pitch-lbsft">
        <description>Pitching moment C_m qbar S cbar</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <property>aero/rcam/Cm</property>
        </product>
      </function>
    </axis>

    <axis name="YAW">
      <function name="aero/moment/yaw-lbsft">
        <description>Yawing moment C_n qbar S cbar</description>
        <product>
          <property>aero/qbar-psf</property>
          <property>metrics/Sw-sqft</property>
          <property>metrics/cbarw-ft</property>
          <property>aero/rcam/Cn</property>
        </product>
      </function>
    </axis>
  </aerodynamics>

</fdm_config>
