<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="RobustExcitation" description="Robust excitation control (Hossain et al. 2013): minimax LQG voltage controller and PSS; inputs and outputs are deviations from the operating point" generationTool="gridfmu 0.1.0" instantiationToken="{2e00e72e-9a5f-5533-a306-c0a780db4276}" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="RobustExcitation" canHandleVariableCommunicationStepSize="true" canBeInstantiatedOnlyOncePerProcess="false" canGetAndSetFMUState="true" canSerializeFMUState="true" hasEventMode="false" providesIntermediateUpdate="false" canReturnEarlyAfterIntermediateUpdate="false"/>
  <UnitDefinitions>
    <Unit name="pu">
      <BaseUnit/>
    </Unit>
    <Unit name="s">
      <BaseUnit s="1"/>
    </Unit>
    <Unit name="1/s">
      <BaseUnit s="-1"/>
    </Unit>
  </UnitDefinitions>
  <LogCategories>
    <Category name="logEvents" description="Events: discrete changes, disturbances, state restores"/>
    <Category name="logStatusWarning" description="Messages of calls that return fmi3Warning"/>
    <Category name="logStatusError" description="Messages of calls that return fmi3Error or fmi3Discard"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi3Fatal"/>
    <Category name="logAll" description="Everything, including call traces"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <Float64 name="time" valueReference="0" causality="independent" variability="continuous" description="Simulation time"/>
    <Float64 name="G4.dVtr" valueReference="1" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G2.dOmega" valueReference="2" causality="input" variability="continuous" unit="pu" start="0.0"/>
    <Float64 name="G4.Vc" valueReference="3" description="excitation signal of the enhanced controller (regulator term Dc·dVtr plus the robust signal), limited" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G2.Vs" valueReference="4" description="PSS output, limited" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Int32 name="order" valueReference="5" description="controller order n (structural: export another design to change it)" causality="local" variability="constant" initial="exact" start="9"/>
    <Float64 name="Ac" valueReference="6" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 0.0 -0.13232816822530705 -0.0005951641750900462 377.02535596096885 -0.0009349542002829085 6831.223282900098 0.000000452643456805952 -0.00006432401206887273 -0.000006502779467339367 0.1341851035079222 -0.0035913234992779003 -0.22110314353542262 1.146320002201624 -0.11989463282956013 67.76276346866094 0.007679443996039331 -0.0038513797135532393 -0.00465721638887849 -0.00311847806659946 0.003683104454145429 -3.7494011448765754 263.7740686335075 -8.26695139525634 -379.0785091235263 0.0125109158319854 -0.35130419072263663 -0.0351107616188033 -8.890697171722953 0.0001621095745446387 -4.7705416317259655 1.9765195286674593 20.401428211340704 -5012.938582594552 0.2390083100317414 -0.009145085816781138 1.0680881049448658 0.13677043927522436 -0.07688197842839657 27.937182229166044 113.08298550423989 12.369047113835846 -3275.4495326005335 -59.465479150765965 -375.02922398984634 -18.749372836971673 -0.21184769230543993 -0.00029196392768382636 -0.18663884040671236 -0.667925076442855 -0.09499070498103032 170.7809782992094 0.4835036333586866 0.42657102979411604 -0.11088368994598034 -0.004698907339735791 -0.00482785274577925 -13.842033710755173 -95.545764822673 23.995966975647804 -21117.792105439916 15.28546978997911 -4.064234365671479 -59.92898789773317 1.7791396634799173 1.0000005521519857 -0.000000013251118484544323 -0.0000004865968181072238 0.00000002110068809513774 -0.00016236890492445357 -0.000000000018734671694637984 -0.0000000020925829587891873 0.00000000013386935662123569 -1.0000000951417891">
      <Dimension start="9"/>
      <Dimension start="9"/>
    </Float64>
    <Float64 name="Bc" valueReference="87" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact" start="1.0 -6831.223215279119 -67.76165400472308 370.50071090535266 4963.080965404739 3275.796368598598 -170.78186102949238 21118.324197209135 1.0001623744345838">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="Cc" valueReference="96" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact" start="0.0 -0.4035232986897343 30.036358240246035 -0.8629136810859238 0.02386180847281258 0.000464309775036981 -0.04000366603995679 -0.005931301496097378 -1.0119589051651519">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="Dc" valueReference="105" description="direct term on dVtr: the regulator (Dc = −kp)" causality="parameter" variability="fixed" initial="exact" start="-1.0"/>
    <Float64 name="Bw" valueReference="106" description="anti-windup input on Vc − Vc_cmd (the design model's input column)" causality="parameter" variability="fixed" initial="exact" start="0.0 0.0 0.0 8.787346221441124 0.0 0.0 0.0 0.0 0.0">
      <Dimension start="9"/>
    </Float64>
    <Float64 name="VcAuthority" valueReference="115" description="limit of the robust signal Cc·x (0: none)" causality="parameter" variability="fixed" initial="exact" unit="pu" start="0.05"/>
    <Int32 name="integratorState" valueReference="116" description="which state is ∫dVtr dt, held on a limit (1-based; 0: none)" causality="local" variability="constant" initial="exact" start="1"/>
    <Boolean name="supervision" valueReference="117" description="fault supervision on: a deep dip forces the field ceiling" causality="parameter" variability="fixed" initial="exact" start="false"/>
    <Float64 name="dipThreshold" valueReference="118" description="dVtr below −this starts forcing" causality="parameter" variability="fixed" initial="exact" unit="pu" start="0.2"/>
    <Float64 name="recoverThreshold" valueReference="119" description="dVtr above −this ends forcing" causality="parameter" variability="fixed" initial="exact" unit="pu" start="0.1"/>
    <Float64 name="holdTime" valueReference="120" description="ceiling held after the recovery" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.0"/>
    <Float64 name="rampTime" valueReference="121" description="ramp from the ceiling back to the command" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.2"/>
    <Float64 name="overvoltage" valueReference="122" description="dVtr above this ends the hold" causality="parameter" variability="fixed" initial="exact" unit="pu" start="0.1"/>
    <Boolean name="resetOnHandback" valueReference="123" description="states reset to the operating point at the hand-back" causality="parameter" variability="fixed" initial="exact" start="true"/>
    <Float64 name="VcMin" valueReference="124" description="lower limit of Vc" causality="parameter" variability="tunable" initial="exact" unit="pu" start="-0.17302967437213268"/>
    <Float64 name="VcMax" valueReference="125" description="upper limit of Vc" causality="parameter" variability="tunable" initial="exact" unit="pu" start="0.10697032562786729"/>
    <Float64 name="Kstab" valueReference="126" description="PSS gain" causality="parameter" variability="fixed" initial="exact" unit="pu" start="5.201654791692941"/>
    <Float64 name="Tw" valueReference="127" description="washout time constant" causality="parameter" variability="fixed" initial="exact" unit="s" start="5.0"/>
    <Float64 name="T1" valueReference="128" description="first lead time constant" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.2523137490743972"/>
    <Float64 name="T2" valueReference="129" description="first lag time constant" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.07448698155340326"/>
    <Float64 name="T3" valueReference="130" description="second lead time constant" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.2523137490743972"/>
    <Float64 name="T4" valueReference="131" description="second lag time constant" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.07448698155340326"/>
    <Float64 name="VsMin" valueReference="132" description="lower limit of Vs" causality="parameter" variability="tunable" initial="exact" unit="pu" start="-0.1"/>
    <Float64 name="VsMax" valueReference="133" description="upper limit of Vs" causality="parameter" variability="tunable" initial="exact" unit="pu" start="0.1"/>
    <Boolean name="enableVc" valueReference="134" description="voltage controller on (else Vc = 0)" causality="parameter" variability="tunable" initial="exact" start="true"/>
    <Boolean name="enablePss" valueReference="135" description="PSS on (else Vs = 0)" causality="parameter" variability="tunable" initial="exact" start="true"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3" dependencies="1"/>
    <Output valueReference="4" dependencies="2"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="4"/>
  </ModelStructure>
</fmiModelDescription>
