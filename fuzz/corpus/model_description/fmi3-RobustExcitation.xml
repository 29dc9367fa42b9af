<?xml version="1.0" encoding="UTF-8"?>
<fmiModelDescription fmiVersion="3.0" modelName="RobustExcitation" description="Robust excitation control (Hossain et al. 2013): minimax LQG voltage controller and PSS; inputs and outputs are deviations from the operating point" generationTool="gridfmu 0.1.0" instantiationToken="{50c9ed77-eea4-5955-a03a-3ef81564e60d}" variableNamingConvention="structured">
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
    <Float64 name="Ac" valueReference="6" causality="parameter" variability="fixed" initial="exact" unit="1/s" start="0.0 376.99111843077515 0.0 6036.568137563883 0.0 0.0 0.0 -0.22016653676938144 0.6686838816545473 -0.11526768970001222 55.11495904984025 0.007613872542257767 -0.007640559959325526 -0.0046090059205378085 -4.885969314085571 520.7238758613071 -15.585290015723054 -371.74055491600217 -0.08926320104352614 1.4899342430212075 -0.22838014429854678 -4.707436841991923 0.02434436214638176 20.416543832798936 -5012.387530831901 0.23848027318508613 -0.00019202621022607508 1.0671773260768307 29.646292612096676 40.32469437510056 13.360149178910428 -4156.88934585065 -56.1170439813998 -366.5039863474879 -18.901141586434044 -0.19079436884848042 -1.3269811235404403 -0.09898306510810334 244.22338784463483 0.4848376109462704 1.040156269701099 -0.11234805142035563 -14.678448652887305 -49.163976371908035 24.181488572533244 -22276.759736474345 15.154047567198074 -12.169420816441445 -57.0385236982177">
      <Dimension start="7"/>
      <Dimension start="7"/>
    </Float64>
    <Float64 name="Bc" valueReference="55" description="observer gain acting on dVtr (Bc = L, eq. 28)" causality="parameter" variability="fixed" initial="exact" start="-6036.568137563883 -55.114945562809936 371.50041717901235 4962.398356309413 4156.911315585671 -244.2234063210623 22276.809570285368">
      <Dimension start="7"/>
    </Float64>
    <Float64 name="Cc" valueReference="62" description="state feedback giving Vc (Cc = K, eq. 29)" causality="parameter" variability="fixed" initial="exact" start="-0.5326887141919264 59.26708993994242 -1.6954480781214814 -0.027331692507104148 -0.011119510608276673 0.16957944676471373 -0.027925738123961614">
      <Dimension start="7"/>
    </Float64>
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
