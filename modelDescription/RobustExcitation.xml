<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RobustExcitation" guid="{2e00e72e-9a5f-5533-a306-c0a780db4276}" description="Robust excitation control (Hossain et al. 2013): minimax LQG voltage controller and PSS; inputs and outputs are deviations from the operating point" generationTool="gridfmu 0.1.0" variableNamingConvention="structured">
  <CoSimulation modelIdentifier="RobustExcitation" canHandleVariableCommunicationStepSize="true" canBeInstantiatedOnlyOncePerProcess="false" canNotUseMemoryManagementFunctions="true" canGetAndSetFMUstate="true" canSerializeFMUstate="true"/>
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
    <Category name="logStatusWarning" description="Messages of calls that return fmi2Warning"/>
    <Category name="logStatusError" description="Messages of calls that return fmi2Error or fmi2Discard"/>
    <Category name="logStatusFatal" description="Messages of calls that return fmi2Fatal"/>
    <Category name="logAll" description="Everything, including call traces"/>
  </LogCategories>
  <DefaultExperiment startTime="0.0" stopTime="10.0" stepSize="0.001"/>
  <ModelVariables>
    <ScalarVariable name="G4.dVtr" valueReference="0" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G2.dOmega" valueReference="1" causality="input" variability="continuous">
      <Real unit="pu" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="G4.Vc" valueReference="2" description="excitation signal of the enhanced controller (regulator term Dc·dVtr plus the robust signal), limited" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G2.Vs" valueReference="3" description="PSS output, limited" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="order" valueReference="0" description="controller order n (structural: export another design to change it)" causality="local" variability="constant" initial="exact">
      <Integer start="9"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[1,1]" valueReference="4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[1,2]" valueReference="5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[1,3]" valueReference="6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[1,4]" valueReference="7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[1,5]" valueReference="8" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[1,6]" valueReference="9" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[1,7]" valueReference="10" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[1,8]" valueReference="11" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[1,9]" valueReference="12" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,1]" valueReference="13" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.13232816822530705"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,2]" valueReference="14" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.0005951641750900462"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,3]" valueReference="15" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="377.02535596096885"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,4]" valueReference="16" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.0009349542002829085"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,5]" valueReference="17" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="6831.223282900098"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,6]" valueReference="18" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.000000452643456805952"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,7]" valueReference="19" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.00006432401206887273"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,8]" valueReference="20" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.000006502779467339367"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,9]" valueReference="21" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.1341851035079222"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,1]" valueReference="22" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.0035913234992779003"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,2]" valueReference="23" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.22110314353542262"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,3]" valueReference="24" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="1.146320002201624"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,4]" valueReference="25" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.11989463282956013"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,5]" valueReference="26" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="67.76276346866094"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,6]" valueReference="27" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.007679443996039331"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,7]" valueReference="28" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.0038513797135532393"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,8]" valueReference="29" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.00465721638887849"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,9]" valueReference="30" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.00311847806659946"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,1]" valueReference="31" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.003683104454145429"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,2]" valueReference="32" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-3.7494011448765754"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,3]" valueReference="33" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="263.7740686335075"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,4]" valueReference="34" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-8.26695139525634"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,5]" valueReference="35" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-379.0785091235263"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,6]" valueReference="36" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.0125109158319854"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,7]" valueReference="37" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.35130419072263663"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,8]" valueReference="38" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.0351107616188033"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,9]" valueReference="39" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-8.890697171722953"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,1]" valueReference="40" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.0001621095745446387"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,2]" valueReference="41" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-4.7705416317259655"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,3]" valueReference="42" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="1.9765195286674593"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,4]" valueReference="43" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="20.401428211340704"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,5]" valueReference="44" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-5012.938582594552"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,6]" valueReference="45" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.2390083100317414"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,7]" valueReference="46" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.009145085816781138"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,8]" valueReference="47" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="1.0680881049448658"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,9]" valueReference="48" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.13677043927522436"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,1]" valueReference="49" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.07688197842839657"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,2]" valueReference="50" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="27.937182229166044"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,3]" valueReference="51" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="113.08298550423989"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,4]" valueReference="52" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="12.369047113835846"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,5]" valueReference="53" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-3275.4495326005335"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,6]" valueReference="54" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-59.465479150765965"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,7]" valueReference="55" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-375.02922398984634"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,8]" valueReference="56" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-18.749372836971673"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,9]" valueReference="57" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.21184769230543993"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,1]" valueReference="58" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.00029196392768382636"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,2]" valueReference="59" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.18663884040671236"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,3]" valueReference="60" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.667925076442855"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,4]" valueReference="61" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.09499070498103032"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,5]" valueReference="62" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="170.7809782992094"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,6]" valueReference="63" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.4835036333586866"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,7]" valueReference="64" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.42657102979411604"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,8]" valueReference="65" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.11088368994598034"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,9]" valueReference="66" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.004698907339735791"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[8,1]" valueReference="67" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.00482785274577925"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[8,2]" valueReference="68" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-13.842033710755173"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[8,3]" valueReference="69" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-95.545764822673"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[8,4]" valueReference="70" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="23.995966975647804"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[8,5]" valueReference="71" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-21117.792105439916"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[8,6]" valueReference="72" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="15.28546978997911"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[8,7]" valueReference="73" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-4.064234365671479"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[8,8]" valueReference="74" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-59.92898789773317"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[8,9]" valueReference="75" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="1.7791396634799173"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[9,1]" valueReference="76" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="1.0000005521519857"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[9,2]" valueReference="77" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.000000013251118484544323"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[9,3]" valueReference="78" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.0000004865968181072238"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[9,4]" valueReference="79" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.00000002110068809513774"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[9,5]" valueReference="80" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.00016236890492445357"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[9,6]" valueReference="81" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.000000000018734671694637984"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[9,7]" valueReference="82" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.0000000020925829587891873"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[9,8]" valueReference="83" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.00000000013386935662123569"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[9,9]" valueReference="84" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-1.0000000951417891"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[1]" valueReference="85" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[2]" valueReference="86" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-6831.223215279119"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[3]" valueReference="87" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-67.76165400472308"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[4]" valueReference="88" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="370.50071090535266"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[5]" valueReference="89" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="4963.080965404739"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[6]" valueReference="90" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="3275.796368598598"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[7]" valueReference="91" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-170.78186102949238"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[8]" valueReference="92" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="21118.324197209135"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[9]" valueReference="93" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="1.0001623744345838"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[1]" valueReference="94" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[2]" valueReference="95" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.4035232986897343"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[3]" valueReference="96" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="30.036358240246035"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[4]" valueReference="97" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.8629136810859238"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[5]" valueReference="98" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.02386180847281258"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[6]" valueReference="99" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.000464309775036981"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[7]" valueReference="100" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.04000366603995679"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[8]" valueReference="101" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.005931301496097378"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[9]" valueReference="102" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.0119589051651519"/>
    </ScalarVariable>
    <ScalarVariable name="Dc" valueReference="103" description="direct term on dVtr: the regulator (Dc = −kp)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bw[1]" valueReference="104" description="anti-windup input on Vc − Vc_cmd (the design model's input column)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bw[2]" valueReference="105" description="anti-windup input on Vc − Vc_cmd (the design model's input column)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bw[3]" valueReference="106" description="anti-windup input on Vc − Vc_cmd (the design model's input column)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bw[4]" valueReference="107" description="anti-windup input on Vc − Vc_cmd (the design model's input column)" causality="parameter" variability="fixed" initial="exact">
      <Real start="8.787346221441124"/>
    </ScalarVariable>
    <ScalarVariable name="Bw[5]" valueReference="108" description="anti-windup input on Vc − Vc_cmd (the design model's input column)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bw[6]" valueReference="109" description="anti-windup input on Vc − Vc_cmd (the design model's input column)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bw[7]" valueReference="110" description="anti-windup input on Vc − Vc_cmd (the design model's input column)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bw[8]" valueReference="111" description="anti-windup input on Vc − Vc_cmd (the design model's input column)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Bw[9]" valueReference="112" description="anti-windup input on Vc − Vc_cmd (the design model's input column)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="VcAuthority" valueReference="113" description="limit of the robust signal Cc·x (0: none)" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="0.05"/>
    </ScalarVariable>
    <ScalarVariable name="integratorState" valueReference="1" description="which state is ∫dVtr dt, held on a limit (1-based; 0: none)" causality="local" variability="constant" initial="exact">
      <Integer start="1"/>
    </ScalarVariable>
    <ScalarVariable name="supervision" valueReference="0" description="fault supervision on: a deep dip forces the field ceiling" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="false"/>
    </ScalarVariable>
    <ScalarVariable name="dipThreshold" valueReference="114" description="dVtr below −this starts forcing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="recoverThreshold" valueReference="115" description="dVtr above −this ends forcing" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="holdTime" valueReference="116" description="ceiling held after the recovery" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="rampTime" valueReference="117" description="ramp from the ceiling back to the command" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.2"/>
    </ScalarVariable>
    <ScalarVariable name="overvoltage" valueReference="118" description="dVtr above this ends the hold" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="resetOnHandback" valueReference="1" description="states reset to the operating point at the hand-back" causality="parameter" variability="fixed" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="VcMin" valueReference="119" description="lower limit of Vc" causality="parameter" variability="tunable" initial="exact">
      <Real unit="pu" start="-0.17302967437213268"/>
    </ScalarVariable>
    <ScalarVariable name="VcMax" valueReference="120" description="upper limit of Vc" causality="parameter" variability="tunable" initial="exact">
      <Real unit="pu" start="0.10697032562786729"/>
    </ScalarVariable>
    <ScalarVariable name="Kstab" valueReference="121" description="PSS gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="5.201654791692941"/>
    </ScalarVariable>
    <ScalarVariable name="Tw" valueReference="122" description="washout time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="T1" valueReference="123" description="first lead time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.2523137490743972"/>
    </ScalarVariable>
    <ScalarVariable name="T2" valueReference="124" description="first lag time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.07448698155340326"/>
    </ScalarVariable>
    <ScalarVariable name="T3" valueReference="125" description="second lead time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.2523137490743972"/>
    </ScalarVariable>
    <ScalarVariable name="T4" valueReference="126" description="second lag time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.07448698155340326"/>
    </ScalarVariable>
    <ScalarVariable name="VsMin" valueReference="127" description="lower limit of Vs" causality="parameter" variability="tunable" initial="exact">
      <Real unit="pu" start="-0.1"/>
    </ScalarVariable>
    <ScalarVariable name="VsMax" valueReference="128" description="upper limit of Vs" causality="parameter" variability="tunable" initial="exact">
      <Real unit="pu" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="enableVc" valueReference="2" description="voltage controller on (else Vc = 0)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="enablePss" valueReference="3" description="PSS on (else Vs = 0)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies="1"/>
      <Unknown index="4" dependencies="2"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
