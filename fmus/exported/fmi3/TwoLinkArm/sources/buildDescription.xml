<?xml version="1.0" encoding="UTF-8"?>
<fmiBuildDescription fmiVersion="3.0">
  <BuildConfiguration modelIdentifier="Rumoca_07415f40_0da9_4a7a_ad6f_286b3e39dfae">
    <SourceFileSet language="C99">
      <SourceFile name="model.c"/>
      <SourceFile name="rmc_rows.c"/>
      <SourceFile name="rmc_isolators.c"/>
      <SourceFile name="rmc_functions.c"/>
      <SourceFile name="rmc_assign.c"/>
      <SourceFile name="rmc_jacobian.c"/>
      <PreprocessorDefinition name="FMI3_OVERRIDE_FUNCTION_PREFIX" value="1" description="Export the unprefixed FMI 3 shared-library ABI"/>
    </SourceFileSet>
  </BuildConfiguration>
</fmiBuildDescription>
