<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RobustExcitation" guid="{5a5a2fb8-dd5b-548b-af9a-29cc597fc7e8}" description="Robust excitation control (Hossain et al. 2013): minimax LQG voltage controller and PSS; inputs and outputs are deviations from the operating point" generationTool="gridfmu 0.1.0" variableNamingConvention="structured">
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
    <ScalarVariable name="G4.Vc" valueReference="2" description="supplementary excitation signal of the voltage controller (eq. 29), limited" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="G2.Vs" valueReference="3" description="PSS output, limited" causality="output" variability="continuous" initial="calculated">
      <Real unit="pu"/>
    </ScalarVariable>
    <ScalarVariable name="order" valueReference="0" description="controller order n (structural: export another design to change it)" causality="local" variability="constant" initial="exact">
      <Integer start="7"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[1,1]" valueReference="4" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[1,2]" valueReference="5" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="376.99111843077515"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[1,3]" valueReference="6" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.0"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[1,4]" valueReference="7" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="45.48746794940925"/>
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
    <ScalarVariable name="Ac[2,1]" valueReference="11" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.23067014523509868"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,2]" valueReference="12" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.003312373850430109"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,3]" valueReference="13" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.11178381338616468"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,4]" valueReference="14" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.12039843703163389"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,5]" valueReference="15" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.011464926223251994"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,6]" valueReference="16" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.00005251826904424758"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,7]" valueReference="17" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.004496567129655252"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,1]" valueReference="18" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="39.07039024301296"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,2]" valueReference="19" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="8746.68590758574"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,3]" valueReference="20" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-199.8595012881028"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,4]" valueReference="21" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.30274531171496427"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,5]" valueReference="22" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-19.523542306242096"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,6]" valueReference="23" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="242.89180259207845"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,7]" valueReference="24" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-24.106101006160646"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,1]" valueReference="25" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-4.39119049989881"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,2]" valueReference="26" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.015017532509647756"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,3]" valueReference="27" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="19.56530358488766"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,4]" valueReference="28" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-5000.291683874918"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,5]" valueReference="29" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.12038685518007904"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,6]" valueReference="30" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.0004900178977903757"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,7]" valueReference="31" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="1.533836034346586"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,1]" valueReference="32" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="7.619031652678711"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,2]" valueReference="33" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.11861595057622791"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,3]" valueReference="34" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="3.5360366778788728"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,4]" valueReference="35" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="19.992271709464646"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,5]" valueReference="36" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-18.503828421460195"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,6]" valueReference="37" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-376.99174491511167"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,7]" valueReference="38" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-5.406115461333667"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,1]" valueReference="39" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.873907085586537"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,2]" valueReference="40" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.04295784334743276"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,3]" valueReference="41" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.4048832778557662"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,4]" valueReference="42" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.013097019168488008"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,5]" valueReference="43" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="2.11958201271348"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,6]" valueReference="44" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.028059316425904274"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,7]" valueReference="45" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.13003560954911722"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,1]" valueReference="46" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-3.4910389505350135"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,2]" valueReference="47" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.08630854542402064"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,3]" valueReference="48" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="6.468875880585578"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,4]" valueReference="49" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-4.1416946119131195"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,5]" valueReference="50" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="4.527932329944138"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,6]" valueReference="51" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.0010004264917481403"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,7]" valueReference="52" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-18.50358492041421"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[1]" valueReference="53" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-45.48746794940925"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[2]" valueReference="54" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.12039843886760783"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[3]" valueReference="55" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.24702318167129486"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[4]" valueReference="56" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="4950.292943912304"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[5]" valueReference="57" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-19.992271743555335"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[6]" valueReference="58" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.01309697016669823"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[7]" valueReference="59" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="4.141694584090245"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[1]" valueReference="60" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="4.469482911861401"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[2]" valueReference="61" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="995.3728572404656"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[3]" valueReference="62" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-22.663811848108804"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[4]" valueReference="63" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.006341178405067626"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[5]" valueReference="64" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-2.2227330850737297"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[6]" valueReference="65" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="27.641087161559803"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[7]" valueReference="66" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-2.7461774475483973"/>
    </ScalarVariable>
    <ScalarVariable name="VcMin" valueReference="67" description="lower limit of Vc" causality="parameter" variability="tunable" initial="exact">
      <Real unit="pu" start="-0.1"/>
    </ScalarVariable>
    <ScalarVariable name="VcMax" valueReference="68" description="upper limit of Vc" causality="parameter" variability="tunable" initial="exact">
      <Real unit="pu" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Kstab" valueReference="69" description="PSS gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="4.432232691701873"/>
    </ScalarVariable>
    <ScalarVariable name="Tw" valueReference="70" description="washout time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="T1" valueReference="71" description="first lead time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.2554889880014471"/>
    </ScalarVariable>
    <ScalarVariable name="T2" valueReference="72" description="first lag time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.07319163673315933"/>
    </ScalarVariable>
    <ScalarVariable name="T3" valueReference="73" description="second lead time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.2554889880014471"/>
    </ScalarVariable>
    <ScalarVariable name="T4" valueReference="74" description="second lag time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.07319163673315933"/>
    </ScalarVariable>
    <ScalarVariable name="VsMin" valueReference="75" description="lower limit of Vs" causality="parameter" variability="tunable" initial="exact">
      <Real unit="pu" start="-0.1"/>
    </ScalarVariable>
    <ScalarVariable name="VsMax" valueReference="76" description="upper limit of Vs" causality="parameter" variability="tunable" initial="exact">
      <Real unit="pu" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="enableVc" valueReference="0" description="voltage controller on (else Vc = 0)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
    <ScalarVariable name="enablePss" valueReference="1" description="PSS on (else Vs = 0)" causality="parameter" variability="tunable" initial="exact">
      <Boolean start="true"/>
    </ScalarVariable>
  </ModelVariables>
  <ModelStructure>
    <Outputs>
      <Unknown index="3" dependencies=""/>
      <Unknown index="4" dependencies="2"/>
    </Outputs>
    <InitialUnknowns>
      <Unknown index="3"/>
      <Unknown index="4"/>
    </InitialUnknowns>
  </ModelStructure>
</fmiModelDescription>
