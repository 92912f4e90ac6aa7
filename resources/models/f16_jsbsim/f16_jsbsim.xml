<?xml version="1.0"?>
<!-- NASA F-16 low-fidelity model (Nguyen et al. 1979, NASA TP-1538; Stevens & Lewis) as a
     JSBSim aircraft file; written by scripts/make_f16_import_models.py. See README.md. -->
<fdm_config name="f16_jsbsim" version="2.0" release="BETA">
  <fileheader>
    <author>Spinscape (re-expression of resources/models/f16)</author>
    <description>NASA F-16 low-fidelity aerodynamics, 20,500 lbf at g = 32.17 ft/s^2</description>
  </fileheader>
  <metrics>
    <wingarea unit="FT2">300</wingarea>
    <wingspan unit="FT">30</wingspan>
    <chord unit="FT">11.32</chord>
    <!-- moment reference xcgr = 0.35 cbar aft of the leading edge (structural x aft) -->
    <location name="AERORP" unit="IN"><x>47.544</x><y>0</y><z>0</z></location>
  </metrics>
  <mass_balance>
    <ixx unit="SLUG*FT2">9496</ixx>
    <iyy unit="SLUG*FT2">55814</iyy>
    <izz unit="SLUG*FT2">63100</izz>
    <!-- JSBSim's ixz is minus the product of inertia: Jxz = 982 slug ft^2 -->
    <ixz unit="SLUG*FT2">-982</ixz>
    <!-- pound-mass giving the built-in's 20,500 lbf / 32.17 ft/s^2 = 637.24 slug -->
    <emptywt unit="LBS">20502.579900740562</emptywt>
    <location name="CG" unit="IN"><x>47.544</x><y>0</y><z>0</z></location>
  </mass_balance>
  <propulsion>
    <!-- thrust along body x through the c.g., as Stevens & Lewis -->
    <engine file="f16_f100">
      <thruster file="direct">
        <location unit="IN"><x>47.544</x><y>0</y><z>0</z></location>
        <orient unit="DEG"><roll>0</roll><pitch>0</pitch><yaw>0</yaw></orient>
      </thruster>
    </engine>
  </propulsion>
  <flight_control name="none"/>
  <aerodynamics file="f16_aerodynamics.xml"/>
</fdm_config>
