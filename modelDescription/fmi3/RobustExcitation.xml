<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="RobustExcitation" description="Robust excitation control (Hossain et al. 2013): minimax LQG voltage controller and PSS; inputs and outputs are deviations from the operating point" generationTool="gridfmu 0.1.0" instantiationToken="{5a5a2fb8-dd5b-548b-af9a-29cc597fc7e8}" variableNamingConvention="structured">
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
    <Float64 name="G4.Vc" valueReference="3" description="supplementary excitation signal of the voltage controller (eq. 29), limited" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Float64 name="G2.Vs" valueReference="4" description="PSS output, limited" causality="output" variability="continuous" initial="calculated" unit="pu"/>
    <Int32 name="order" valueReference="5" description="controller order n (structural: export another design to change it)" causality="local" variability="constant" initial="exact" start="7"/>
    <Float64 name="Ac[1,1]" valueReference="6" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="0.0"/>
    <Float64 name="Ac[1,2]" valueReference="7" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="376.99111843077515"/>
    <Float64 name="Ac[1,3]" valueReference="8" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="0.0"/>
    <Float64 name="Ac[1,4]" valueReference="9" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="6036.568137563883"/>
    <Float64 name="Ac[1,5]" valueReference="10" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="0.0"/>
    <Float64 name="Ac[1,6]" valueReference="11" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="0.0"/>
    <Float64 name="Ac[1,7]" valueReference="12" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="0.0"/>
    <Float64 name="Ac[2,1]" valueReference="13" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-0.22016653676938144"/>
    <Float64 name="Ac[2,2]" valueReference="14" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="0.6686838816545473"/>
    <Float64 name="Ac[2,3]" valueReference="15" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-0.11526768970001222"/>
    <Float64 name="Ac[2,4]" valueReference="16" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="55.11495904984025"/>
    <Float64 name="Ac[2,5]" valueReference="17" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="0.007613872542257767"/>
    <Float64 name="Ac[2,6]" valueReference="18" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-0.007640559959325526"/>
    <Float64 name="Ac[2,7]" valueReference="19" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-0.0046090059205378085"/>
    <Float64 name="Ac[3,1]" valueReference="20" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-4.885969314085571"/>
    <Float64 name="Ac[3,2]" valueReference="21" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="520.7238758613071"/>
    <Float64 name="Ac[3,3]" valueReference="22" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-15.585290015723054"/>
    <Float64 name="Ac[3,4]" valueReference="23" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-371.74055491600217"/>
    <Float64 name="Ac[3,5]" valueReference="24" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-0.08926320104352614"/>
    <Float64 name="Ac[3,6]" valueReference="25" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="1.4899342430212075"/>
    <Float64 name="Ac[3,7]" valueReference="26" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-0.22838014429854678"/>
    <Float64 name="Ac[4,1]" valueReference="27" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-4.707436841991923"/>
    <Float64 name="Ac[4,2]" valueReference="28" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="0.02434436214638176"/>
    <Float64 name="Ac[4,3]" valueReference="29" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="20.416543832798936"/>
    <Float64 name="Ac[4,4]" valueReference="30" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-5012.387530831901"/>
    <Float64 name="Ac[4,5]" valueReference="31" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="0.23848027318508613"/>
    <Float64 name="Ac[4,6]" valueReference="32" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-0.00019202621022607508"/>
    <Float64 name="Ac[4,7]" valueReference="33" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="1.0671773260768307"/>
    <Float64 name="Ac[5,1]" valueReference="34" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="29.646292612096676"/>
    <Float64 name="Ac[5,2]" valueReference="35" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="40.32469437510056"/>
    <Float64 name="Ac[5,3]" valueReference="36" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="13.360149178910428"/>
    <Float64 name="Ac[5,4]" valueReference="37" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-4156.88934585065"/>
    <Float64 name="Ac[5,5]" valueReference="38" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-56.1170439813998"/>
    <Float64 name="Ac[5,6]" valueReference="39" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-366.5039863474879"/>
    <Float64 name="Ac[5,7]" valueReference="40" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-18.901141586434044"/>
    <Float64 name="Ac[6,1]" valueReference="41" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-0.19079436884848042"/>
    <Float64 name="Ac[6,2]" valueReference="42" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-1.3269811235404403"/>
    <Float64 name="Ac[6,3]" valueReference="43" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-0.09898306510810334"/>
    <Float64 name="Ac[6,4]" valueReference="44" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="244.22338784463483"/>
    <Float64 name="Ac[6,5]" valueReference="45" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="0.4848376109462704"/>
    <Float64 name="Ac[6,6]" valueReference="46" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="1.040156269701099"/>
    <Float64 name="Ac[6,7]" valueReference="47" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-0.11234805142035563"/>
    <Float64 name="Ac[7,1]" valueReference="48" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-14.678448652887305"/>
    <Float64 name="Ac[7,2]" valueReference="49" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-49.163976371908035"/>
    <Float64 name="Ac[7,3]" valueReference="50" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="24.181488572533244"/>
    <Float64 name="Ac[7,4]" valueReference="51" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-22276.759736474345"/>
    <Float64 name="Ac[7,5]" valueReference="52" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="15.154047567198074"/>
    <Float64 name="Ac[7,6]" valueReference="53" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-12.169420816441445"/>
    <Float64 name="Ac[7,7]" valueReference="54" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="-57.0385236982177"/>
    <Float64 name="Bc[1]" valueReference="55" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact" start="-6036.568137563883"/>
    <Float64 name="Bc[2]" valueReference="56" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact" start="-55.114945562809936"/>
    <Float64 name="Bc[3]" valueReference="57" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact" start="371.50041717901235"/>
    <Float64 name="Bc[4]" valueReference="58" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact" start="4962.398356309413"/>
    <Float64 name="Bc[5]" valueReference="59" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact" start="4156.911315585671"/>
    <Float64 name="Bc[6]" valueReference="60" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact" start="-244.2234063210623"/>
    <Float64 name="Bc[7]" valueReference="61" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact" start="22276.809570285368"/>
    <Float64 name="Cc[1]" valueReference="62" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact" start="-0.5326887141919264"/>
    <Float64 name="Cc[2]" valueReference="63" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact" start="59.26708993994242"/>
    <Float64 name="Cc[3]" valueReference="64" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact" start="-1.6954480781214814"/>
    <Float64 name="Cc[4]" valueReference="65" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact" start="-0.027331692507104148"/>
    <Float64 name="Cc[5]" valueReference="66" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact" start="-0.011119510608276673"/>
    <Float64 name="Cc[6]" valueReference="67" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact" start="0.16957944676471373"/>
    <Float64 name="Cc[7]" valueReference="68" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact" start="-0.027925738123961614"/>
    <Float64 name="VcMin" valueReference="69" description="lower limit of Vc" causality="parameter" variability="tunable" initial="exact" unit="pu" start="-0.1"/>
    <Float64 name="VcMax" valueReference="70" description="upper limit of Vc" causality="parameter" variability="tunable" initial="exact" unit="pu" start="0.1"/>
    <Float64 name="Kstab" valueReference="71" description="PSS gain" causality="parameter" variability="fixed" initial="exact" unit="pu" start="5.341147641479762"/>
    <Float64 name="Tw" valueReference="72" description="washout time constant" causality="parameter" variability="fixed" initial="exact" unit="s" start="5.0"/>
    <Float64 name="T1" valueReference="73" description="first lead time constant" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.2520554471204381"/>
    <Float64 name="T2" valueReference="74" description="first lag time constant" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.07420877630093037"/>
    <Float64 name="T3" valueReference="75" description="second lead time constant" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.2520554471204381"/>
    <Float64 name="T4" valueReference="76" description="second lag time constant" causality="parameter" variability="fixed" initial="exact" unit="s" start="0.07420877630093037"/>
    <Float64 name="VsMin" valueReference="77" description="lower limit of Vs" causality="parameter" variability="tunable" initial="exact" unit="pu" start="-0.1"/>
    <Float64 name="VsMax" valueReference="78" description="upper limit of Vs" causality="parameter" variability="tunable" initial="exact" unit="pu" start="0.1"/>
    <Boolean name="enableVc" valueReference="79" description="voltage controller on (else Vc = 0)" causality="parameter" variability="tunable" initial="exact" start="true"/>
    <Boolean name="enablePss" valueReference="80" description="PSS on (else Vs = 0)" causality="parameter" variability="tunable" initial="exact" start="true"/>
  </ModelVariables>
  <ModelStructure>
    <Output valueReference="3" dependencies=""/>
    <Output valueReference="4" dependencies="2"/>
    <InitialUnknown valueReference="3"/>
    <InitialUnknown valueReference="4"/>
  </ModelStructure>
</fmiModelDescription>
