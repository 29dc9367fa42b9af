<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="2.0" modelName="RobustExcitation" guid="{50c9ed77-eea4-5955-a03a-3ef81564e60d}" description="Robust excitation control (Hossain et al. 2013): minimax LQG voltage controller and PSS; inputs and outputs are deviations from the operating point" generationTool="gridfmu 0.1.0" variableNamingConvention="structured">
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
      <Real unit="1/s" start="6036.568137563883"/>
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
      <Real unit="1/s" start="-0.22016653676938144"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,2]" valueReference="12" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.6686838816545473"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,3]" valueReference="13" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.11526768970001222"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,4]" valueReference="14" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="55.11495904984025"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,5]" valueReference="15" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.007613872542257767"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,6]" valueReference="16" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.007640559959325526"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[2,7]" valueReference="17" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.0046090059205378085"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,1]" valueReference="18" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-4.885969314085571"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,2]" valueReference="19" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="520.7238758613071"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,3]" valueReference="20" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-15.585290015723054"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,4]" valueReference="21" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-371.74055491600217"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,5]" valueReference="22" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.08926320104352614"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,6]" valueReference="23" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="1.4899342430212075"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[3,7]" valueReference="24" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.22838014429854678"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,1]" valueReference="25" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-4.707436841991923"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,2]" valueReference="26" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.02434436214638176"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,3]" valueReference="27" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="20.416543832798936"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,4]" valueReference="28" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-5012.387530831901"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,5]" valueReference="29" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.23848027318508613"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,6]" valueReference="30" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.00019202621022607508"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[4,7]" valueReference="31" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="1.0671773260768307"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,1]" valueReference="32" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="29.646292612096676"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,2]" valueReference="33" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="40.32469437510056"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,3]" valueReference="34" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="13.360149178910428"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,4]" valueReference="35" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-4156.88934585065"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,5]" valueReference="36" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-56.1170439813998"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,6]" valueReference="37" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-366.5039863474879"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[5,7]" valueReference="38" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-18.901141586434044"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,1]" valueReference="39" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.19079436884848042"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,2]" valueReference="40" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-1.3269811235404403"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,3]" valueReference="41" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.09898306510810334"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,4]" valueReference="42" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="244.22338784463483"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,5]" valueReference="43" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="0.4848376109462704"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,6]" valueReference="44" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="1.040156269701099"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[6,7]" valueReference="45" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-0.11234805142035563"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,1]" valueReference="46" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-14.678448652887305"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,2]" valueReference="47" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-49.163976371908035"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,3]" valueReference="48" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="24.181488572533244"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,4]" valueReference="49" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-22276.759736474345"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,5]" valueReference="50" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="15.154047567198074"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,6]" valueReference="51" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-12.169420816441445"/>
    </ScalarVariable>
    <ScalarVariable name="Ac[7,7]" valueReference="52" causality="parameter" variability="fixed" initial="exact">
      <Real unit="1/s" start="-57.0385236982177"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[1]" valueReference="53" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-6036.568137563883"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[2]" valueReference="54" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-55.114945562809936"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[3]" valueReference="55" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="371.50041717901235"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[4]" valueReference="56" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="4962.398356309413"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[5]" valueReference="57" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="4156.911315585671"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[6]" valueReference="58" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-244.2234063210623"/>
    </ScalarVariable>
    <ScalarVariable name="Bc[7]" valueReference="59" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact">
      <Real start="22276.809570285368"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[1]" valueReference="60" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.5326887141919264"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[2]" valueReference="61" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="59.26708993994242"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[3]" valueReference="62" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-1.6954480781214814"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[4]" valueReference="63" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.027331692507104148"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[5]" valueReference="64" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.011119510608276673"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[6]" valueReference="65" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="0.16957944676471373"/>
    </ScalarVariable>
    <ScalarVariable name="Cc[7]" valueReference="66" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact">
      <Real start="-0.027925738123961614"/>
    </ScalarVariable>
    <ScalarVariable name="VcMin" valueReference="67" description="lower limit of Vc" causality="parameter" variability="tunable" initial="exact">
      <Real unit="pu" start="-0.1"/>
    </ScalarVariable>
    <ScalarVariable name="VcMax" valueReference="68" description="upper limit of Vc" causality="parameter" variability="tunable" initial="exact">
      <Real unit="pu" start="0.1"/>
    </ScalarVariable>
    <ScalarVariable name="Kstab" valueReference="69" description="PSS gain" causality="parameter" variability="fixed" initial="exact">
      <Real unit="pu" start="5.341147641479762"/>
    </ScalarVariable>
    <ScalarVariable name="Tw" valueReference="70" description="washout time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="5.0"/>
    </ScalarVariable>
    <ScalarVariable name="T1" valueReference="71" description="first lead time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.2520554471204381"/>
    </ScalarVariable>
    <ScalarVariable name="T2" valueReference="72" description="first lag time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.07420877630093037"/>
    </ScalarVariable>
    <ScalarVariable name="T3" valueReference="73" description="second lead time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.2520554471204381"/>
    </ScalarVariable>
    <ScalarVariable name="T4" valueReference="74" description="second lag time constant" causality="parameter" variability="fixed" initial="exact">
      <Real unit="s" start="0.07420877630093037"/>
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
