<?xml version="1.0"?>
<!-- NASA F-16 low-fidelity aerodynamics (TP-1538 / Stevens & Lewis) in JSBSim form;
     written by scripts/make_f16_import_models.py from resources/models/f16. -->
<aerodynamics>
  <!-- Control normalisations of the build-up, reused by several coefficients. -->
  <function name="aero/f16/dail">
    <quotient><property>fcs/left-aileron-pos-deg</property><value>20</value></quotient>
  </function>
  <function name="aero/f16/drdr">
    <quotient><property>fcs/rudder-pos-deg</property><value>30</value></quotient>
  </function>
  <axis name="X">
    <function name="aero/coefficient/CX0">
      <description>CX0(alpha, el)</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <table name="CX0">
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <independentVar lookup="column">fcs/elevator-pos-deg</independentVar>
          <tableData>
                        -24       -12         0        12        24
               -10   -0.099    -0.048    -0.022     -0.04    -0.083
                -5   -0.081    -0.038     -0.02    -0.038    -0.073
                 0   -0.081     -0.04    -0.021    -0.039    -0.076
                 5   -0.063    -0.021    -0.004    -0.025    -0.072
                10   -0.025     0.016     0.032     0.006    -0.046
                15    0.044     0.083     0.094     0.062     0.012
                20    0.097     0.127     0.128     0.087     0.024
                25    0.113     0.137      0.13     0.085     0.025
                30    0.145     0.162     0.154       0.1     0.043
                35    0.167     0.177     0.161      0.11     0.053
                40    0.174     0.179     0.155     0.104     0.047
                45    0.166     0.167     0.138     0.091      0.04
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/coefficient/CXq">
      <description>CXq (cbar|b)/2V q [NASA damping table, per rad]</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <property>aero/ci2vel</property>
        <property>velocities/q-aero-rad_sec</property>
        <table name="CXq">
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <tableData>
               -10   -0.267
                -5    -0.11
                 0    0.308
                 5     1.34
                10     2.08
                15     2.91
                20     2.76
                25     2.05
                30      1.5
                35     1.49
                40     1.83
                45     1.21
          </tableData>
        </table>
      </product>
    </function>
  </axis>
  <axis name="Y">
    <function name="aero/coefficient/CYb">
      <description>-0.02 beta[deg]</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <value>-0.02</value>
        <property>aero/beta-deg</property>
      </product>
    </function>
    <function name="aero/coefficient/CYda">
      <description>0.021 ail/20</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <value>0.021</value>
        <property>aero/f16/dail</property>
      </product>
    </function>
    <function name="aero/coefficient/CYdr">
      <description>0.086 rdr/30</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <value>0.086</value>
        <property>aero/f16/drdr</property>
      </product>
    </function>
    <function name="aero/coefficient/CYr">
      <description>CYr (cbar|b)/2V r [NASA damping table, per rad]</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <property>aero/bi2vel</property>
        <property>velocities/r-aero-rad_sec</property>
        <table name="CYr">
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <tableData>
               -10    0.882
                -5    0.852
                 0    0.876
                 5    0.958
                10    0.962
                15    0.974
                20    0.819
                25    0.483
                30     0.59
                35     1.21
                40   -0.493
                45    -1.04
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/coefficient/CYp">
      <description>CYp (cbar|b)/2V p [NASA damping table, per rad]</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <property>aero/bi2vel</property>
        <property>velocities/p-aero-rad_sec</property>
        <table name="CYp">
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <tableData>
               -10   -0.108
                -5   -0.108
                 0   -0.188
                 5     0.11
                10    0.258
                15    0.226
                20    0.344
                25    0.362
                30    0.611
                35    0.529
                40    0.298
                45   -0.227
          </tableData>
        </table>
      </product>
    </function>
  </axis>
  <axis name="Z">
    <function name="aero/coefficient/CZ0">
      <description>CZ0(alpha) (1 - (beta/57.3)^2)</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <table name="CZ0">
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <tableData>
               -10     0.77
                -5    0.241
                 0     -0.1
                 5   -0.416
                10   -0.731
                15   -1.053
                20   -1.366
                25   -1.646
                30   -1.917
                35    -2.12
                40   -2.248
                45   -2.229
          </tableData>
        </table>
        <difference><value>1</value><pow><quotient><property>aero/beta-deg</property><value>57.3</value></quotient><value>2</value></pow></difference>
      </product>
    </function>
    <function name="aero/coefficient/CZde">
      <description>-0.19 el/25</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <value>-0.19</value>
        <quotient><property>fcs/elevator-pos-deg</property><value>25</value></quotient>
      </product>
    </function>
    <function name="aero/coefficient/CZq">
      <description>CZq (cbar|b)/2V q [NASA damping table, per rad]</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <property>aero/ci2vel</property>
        <property>velocities/q-aero-rad_sec</property>
        <table name="CZq">
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <tableData>
               -10     -8.8
                -5    -25.8
                 0    -28.9
                 5    -31.4
                10    -31.2
                15    -30.7
                20    -27.7
                25    -28.2
                30      -29
                35    -29.8
                40    -38.3
                45    -35.3
          </tableData>
        </table>
      </product>
    </function>
  </axis>
  <axis name="ROLL">
    <function name="aero/coefficient/Cl0">
      <description>sgn(beta) CL0(alpha, |beta|)</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <property>metrics/bw-ft</property>
        <sign><property>aero/beta-rad</property></sign>
        <table name="CL0">
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <independentVar lookup="column">aero/mag-beta-deg</independentVar>
          <tableData>
                          0         5        10        15        20        25        30
               -10        0    -0.001    -0.003    -0.001         0     0.007     0.009
                -5        0    -0.004    -0.009     -0.01     -0.01     -0.01    -0.011
                 0        0    -0.008    -0.017     -0.02    -0.022    -0.023    -0.023
                 5        0    -0.012    -0.024     -0.03    -0.034    -0.034    -0.037
                10        0    -0.016     -0.03    -0.039    -0.047    -0.049     -0.05
                15        0    -0.022    -0.041    -0.054     -0.06    -0.063    -0.068
                20        0    -0.022    -0.045    -0.057    -0.069    -0.081    -0.089
                25        0    -0.021     -0.04    -0.054    -0.067    -0.079    -0.088
                30        0    -0.015    -0.016    -0.023    -0.033     -0.06    -0.091
                35        0    -0.008    -0.002    -0.006    -0.036    -0.058    -0.076
                40        0    -0.013     -0.01    -0.014    -0.035    -0.062    -0.077
                45        0    -0.015    -0.019    -0.027    -0.035    -0.059    -0.076
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/coefficient/Clda">
      <description>DLDA(alpha, beta) ail/20</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <property>metrics/bw-ft</property>
        <property>aero/f16/dail</property>
        <table name="DLDA">
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <independentVar lookup="column">aero/beta-deg</independentVar>
          <tableData>
                        -30       -20       -10         0        10        20        30
               -10   -0.041    -0.041    -0.042     -0.04    -0.043    -0.044    -0.043
                -5   -0.052    -0.053    -0.053    -0.052    -0.049    -0.048    -0.049
                 0   -0.053    -0.053    -0.052    -0.051    -0.048    -0.048    -0.047
                 5   -0.056    -0.053    -0.051    -0.052    -0.049    -0.047    -0.045
                10    -0.05     -0.05    -0.049    -0.048    -0.043    -0.042    -0.042
                15   -0.056    -0.051    -0.049    -0.048    -0.042    -0.041    -0.037
                20   -0.082    -0.066    -0.043    -0.042    -0.042     -0.02    -0.003
                25   -0.059    -0.043    -0.035    -0.037    -0.036    -0.028    -0.013
                30   -0.042    -0.038    -0.026    -0.031    -0.025    -0.013     -0.01
                35   -0.038    -0.027    -0.016    -0.026    -0.021    -0.014    -0.003
                40   -0.027    -0.023    -0.018    -0.017    -0.016    -0.011    -0.007
                45   -0.017    -0.016    -0.014    -0.012    -0.011     -0.01    -0.008
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/coefficient/Cldr">
      <description>DLDR(alpha, beta) rdr/30</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <property>metrics/bw-ft</property>
        <property>aero/f16/drdr</property>
        <table name="DLDR">
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <independentVar lookup="column">aero/beta-deg</independentVar>
          <tableData>
                        -30       -20       -10         0        10        20        30
               -10    0.005     0.007     0.013     0.018     0.015     0.021     0.023
                -5    0.017     0.016     0.013     0.015     0.014     0.011      0.01
                 0    0.014     0.014     0.011     0.015     0.013      0.01     0.011
                 5     0.01     0.014     0.012     0.014     0.013     0.011     0.011
                10   -0.005     0.013     0.011     0.014     0.012      0.01     0.011
                15    0.009     0.009     0.009     0.014     0.011     0.009      0.01
                20    0.019     0.012     0.008     0.014     0.011     0.008     0.008
                25    0.005     0.005     0.005     0.015      0.01      0.01      0.01
                30        0         0         0     0.013     0.008     0.006     0.006
                35   -0.005     0.004     0.005     0.011     0.008     0.005     0.014
                40   -0.011     0.009     0.003     0.006     0.007         0      0.02
                45    0.008     0.007     0.005     0.001     0.003     0.001         0
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/coefficient/Clr">
      <description>Clr (cbar|b)/2V r [NASA damping table, per rad]</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <property>metrics/bw-ft</property>
        <property>aero/bi2vel</property>
        <property>velocities/r-aero-rad_sec</property>
        <table name="Clr">
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <tableData>
               -10   -0.126
                -5   -0.026
                 0    0.063
                 5    0.113
                10    0.208
                15     0.23
                20    0.319
                25    0.437
                30     0.68
                35      0.1
                40    0.447
                45    -0.33
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/coefficient/Clp">
      <description>Clp (cbar|b)/2V p [NASA damping table, per rad]</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <property>metrics/bw-ft</property>
        <property>aero/bi2vel</property>
        <property>velocities/p-aero-rad_sec</property>
        <table name="Clp">
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <tableData>
               -10    -0.36
                -5   -0.359
                 0   -0.443
                 5    -0.42
                10   -0.383
                15   -0.375
                20   -0.329
                25   -0.294
                30    -0.23
                35    -0.21
                40    -0.12
                45     -0.1
          </tableData>
        </table>
      </product>
    </function>
  </axis>
  <axis name="PITCH">
    <function name="aero/coefficient/Cm0">
      <description>CM0(alpha, el)</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <property>metrics/cbarw-ft</property>
        <table name="CM0">
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <independentVar lookup="column">fcs/elevator-pos-deg</independentVar>
          <tableData>
                        -24       -12         0        12        24
               -10    0.205     0.081    -0.046    -0.174    -0.259
                -5    0.168     0.077     -0.02    -0.145    -0.202
                 0    0.186     0.107    -0.009    -0.121    -0.184
                 5    0.196      0.11    -0.005    -0.127    -0.193
                10    0.213      0.11    -0.006    -0.129    -0.199
                15    0.251     0.141      0.01    -0.102     -0.15
                20    0.245     0.127     0.006    -0.097     -0.16
                25    0.238     0.119    -0.001    -0.113    -0.167
                30    0.252     0.133     0.014    -0.087    -0.104
                35    0.231     0.108         0    -0.084    -0.076
                40    0.198     0.081    -0.013    -0.069    -0.041
                45    0.192     0.093     0.032    -0.006    -0.005
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/coefficient/Cmq">
      <description>Cmq (cbar|b)/2V q [NASA damping table, per rad]</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <property>metrics/cbarw-ft</property>
        <property>aero/ci2vel</property>
        <property>velocities/q-aero-rad_sec</property>
        <table name="Cmq">
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <tableData>
               -10    -7.21
                -5     -5.4
                 0    -5.23
                 5    -5.26
                10    -6.11
                15    -6.64
                20    -5.69
                25       -6
                30     -6.2
                35     -6.4
                40     -6.6
                45       -6
          </tableData>
        </table>
      </product>
    </function>
  </axis>
  <axis name="YAW">
    <function name="aero/coefficient/Cn0">
      <description>sgn(beta) CN0(alpha, |beta|)</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <property>metrics/bw-ft</property>
        <sign><property>aero/beta-rad</property></sign>
        <table name="CN0">
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <independentVar lookup="column">aero/mag-beta-deg</independentVar>
          <tableData>
                          0         5        10        15        20        25        30
               -10        0     0.018     0.038     0.056     0.064     0.074     0.079
                -5        0     0.019     0.042     0.057     0.077     0.086      0.09
                 0        0     0.018     0.042     0.059     0.076     0.093     0.106
                 5        0     0.019     0.042     0.058     0.074     0.089     0.106
                10        0     0.019     0.043     0.058     0.073      0.08     0.096
                15        0     0.018     0.039     0.053     0.057     0.062      0.08
                20        0     0.013      0.03     0.032     0.029     0.049     0.068
                25        0     0.007     0.017     0.012     0.007     0.022      0.03
                30        0     0.004     0.004     0.002     0.012     0.028     0.064
                35        0    -0.014    -0.035    -0.046    -0.034    -0.012     0.015
                40        0    -0.017    -0.047    -0.071    -0.065    -0.002     0.011
                45        0    -0.033    -0.057    -0.073    -0.041    -0.013    -0.001
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/coefficient/Cnda">
      <description>DNDA(alpha, beta) ail/20</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <property>metrics/bw-ft</property>
        <property>aero/f16/dail</property>
        <table name="DNDA">
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <independentVar lookup="column">aero/beta-deg</independentVar>
          <tableData>
                        -30       -20       -10         0        10        20        30
               -10    0.001     0.002    -0.006    -0.011    -0.015    -0.024    -0.022
                -5   -0.027    -0.014    -0.008    -0.011    -0.015     -0.01     0.002
                 0   -0.017    -0.016    -0.006     -0.01    -0.014    -0.004    -0.003
                 5   -0.013    -0.016    -0.006    -0.009    -0.012    -0.002    -0.005
                10   -0.012    -0.014    -0.005    -0.008    -0.011    -0.001    -0.003
                15   -0.016    -0.019    -0.008    -0.006    -0.008     0.003    -0.001
                20    0.001    -0.021    -0.005         0    -0.002     0.014    -0.009
                25    0.017     0.002     0.007     0.004     0.002     0.006    -0.009
                30    0.011     0.012     0.004     0.007     0.006    -0.001    -0.001
                35    0.017     0.016     0.007      0.01     0.012     0.004     0.003
                40    0.008     0.015     0.006     0.004     0.011     0.004    -0.002
                45    0.016     0.011     0.006      0.01     0.011     0.006     0.001
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/coefficient/Cndr">
      <description>DNDR(alpha, beta) rdr/30</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <property>metrics/bw-ft</property>
        <property>aero/f16/drdr</property>
        <table name="DNDR">
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <independentVar lookup="column">aero/beta-deg</independentVar>
          <tableData>
                        -30       -20       -10         0        10        20        30
               -10   -0.018    -0.028    -0.037    -0.048    -0.043    -0.052    -0.062
                -5   -0.052    -0.051    -0.041    -0.045    -0.044    -0.034    -0.034
                 0   -0.052    -0.043    -0.038    -0.045    -0.041    -0.036    -0.027
                 5   -0.052    -0.046     -0.04    -0.045    -0.041    -0.036    -0.028
                10   -0.054    -0.045     -0.04    -0.044     -0.04    -0.035    -0.027
                15   -0.049    -0.049    -0.038    -0.045    -0.038    -0.028    -0.027
                20   -0.059    -0.057    -0.037    -0.047    -0.034    -0.024    -0.023
                25   -0.051    -0.052     -0.03    -0.048    -0.035    -0.023    -0.023
                30    -0.03     -0.03    -0.027    -0.049    -0.035     -0.02    -0.019
                35   -0.037    -0.033    -0.024    -0.045    -0.029    -0.016    -0.009
                40   -0.026     -0.03    -0.019    -0.033    -0.022     -0.01    -0.025
                45   -0.013    -0.008    -0.013    -0.016    -0.009    -0.014     -0.01
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/coefficient/Cnr">
      <description>Cnr (cbar|b)/2V r [NASA damping table, per rad]</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <property>metrics/bw-ft</property>
        <property>aero/bi2vel</property>
        <property>velocities/r-aero-rad_sec</property>
        <table name="Cnr">
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <tableData>
               -10    -0.38
                -5   -0.363
                 0   -0.378
                 5   -0.386
                10    -0.37
                15   -0.453
                20    -0.55
                25   -0.582
                30   -0.595
                35   -0.637
                40    -1.02
                45    -0.84
          </tableData>
        </table>
      </product>
    </function>
    <function name="aero/coefficient/Cnp">
      <description>Cnp (cbar|b)/2V p [NASA damping table, per rad]</description>
      <product>
        <property>aero/qbar-psf</property>
        <property>metrics/Sw-sqft</property>
        <property>metrics/bw-ft</property>
        <property>aero/bi2vel</property>
        <property>velocities/p-aero-rad_sec</property>
        <table name="Cnp">
          <independentVar lookup="row">aero/alpha-deg</independentVar>
          <tableData>
               -10    0.061
                -5    0.052
                 0    0.052
                 5   -0.012
                10   -0.013
                15   -0.024
                20     0.05
                25     0.15
                30     0.13
                35    0.158
                40     0.24
                45     0.15
          </tableData>
        </table>
      </product>
    </function>
  </axis>
</aerodynamics>
