# Exported FMUs: the C sources rumoca generated from modelica/AFTC (fmus/exported/, committed,
# regenerated only by `make export`) compiled into FMI 2.0 and FMI 3.0 FMUs. Included by the
# Makefile; see fmus/README.md, "Two families of FMUs".
#   make exported   compile fmus/exported/ into fmus/dist/exported/ (seconds)
#   make export     rebuild the exporter if it is not cached (~30 min), regenerate fmus/exported/
#   make export-check   the same exporter, into a temporary folder: fail if fmus/exported/ differs

EXPORTED     := fmus/exported
EXP_DIST     := $(DIST)/exported
EXP_BUILD    := $(BUILD)/exported
EXP_FMUS     := $(PLANTS:%=$(EXP_DIST)/%.fmu) $(PLANTS:%=$(EXP_DIST)/fmi3/%.fmu)
# The project's flags; the generated drive has one unused parameter (rmc_init_tangent's seed).
EXP_CFLAGS   := $(CFLAGS) -Wno-unused-parameter
# A binary FMU exports the standard names: drop the static-linking prefix the sources declare.
EXP_FMI3_FLAGS := -DFMI3_OVERRIDE_FUNCTION_PREFIX
EXP_ID        = $$(sed -n 's/.*<CoSimulation[^>]*modelIdentifier="\([^"]*\)".*/\1/p' $(1)/modelDescription.xml)

.PHONY: exported export export-check

exported: $(EXP_FMUS)

fmus test: exported

# $(call exported_fmu,FMI_VERSION,PLATFORM_FOLDER,FLAGS): build $@ from fmus/exported/FMI_VERSION/$*
define exported_fmu
	@rm -rf $(EXP_BUILD)/$(1)/$* && mkdir -p $(EXP_BUILD)/$(1)/$*/binaries/$(2) $(dir $@)
	cp -r $(EXPORTED)/$(1)/$*/. $(EXP_BUILD)/$(1)/$*/
	id=$(call EXP_ID,$(EXPORTED)/$(1)/$*) && test -n "$$id" && \
	  $(CC) $(EXP_CFLAGS) $(3) -shared -I$(FMI_INC) -o $(EXP_BUILD)/$(1)/$*/binaries/$(2)/$$id.so \
	    $(EXPORTED)/$(1)/$*/sources/*.c -lm
	rm -f $@
	cd $(EXP_BUILD)/$(1)/$* && $(abspath $(PY)) -m zipfile -c $(abspath $@) $$(ls)
endef

$(EXP_DIST)/fmi3/%.fmu: $(EXPORTED)/fmi3/%/modelDescription.xml $(EXPORTED)/manifest.json fmus/exported.mk $(STAMP)
	$(call exported_fmu,fmi3,x86_64-linux,$(EXP_FMI3_FLAGS))

$(EXP_DIST)/%.fmu: $(EXPORTED)/fmi2/%/modelDescription.xml $(EXPORTED)/manifest.json fmus/exported.mk $(STAMP)
	$(call exported_fmu,fmi2,linux64)

export: $(STAMP)
	exporter=$$(PYTHON=$(abspath $(PY)) tools/build_exporter.sh) && \
	  $(PY) tools/export_fmus.py "$$exporter"
	$(MAKE) exported

export-check: $(STAMP)
	exporter=$$(PYTHON=$(abspath $(PY)) tools/build_exporter.sh) && \
	  $(PY) tools/export_fmus.py "$$exporter" --check
