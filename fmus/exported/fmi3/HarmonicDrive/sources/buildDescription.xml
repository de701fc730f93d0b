<?xml version="1.0" encoding="UTF-8"?>
<fmiBuildDescription fmiVersion="3.0">
  <BuildConfiguration modelIdentifier="Rumoca_2c27a921_68d0_4208_be32_218c0a39b7bf">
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
