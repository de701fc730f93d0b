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

# Built by zig for the platforms of the C FMUs (Makefile): FMI 2.0 linux64, win64 and darwin64
# (universal), FMI 3.0 every folder of PLATFORMS3.
# clang, unlike gcc, warns about an unused static inline function of a .c file (model.c has one),
# and about the standard FMI 3.0 header's `()` callback types, which sources/ carries beside
# the model (so they are not system headers there).
EXP_ZIG_FLAGS := $(EXP_CFLAGS) -Wno-unused-function -Wno-strict-prototypes -ffp-contract=off -s
EXP_FMI2     := x86_64-linux x86_64-windows x86_64-darwin aarch64-darwin
exp_link      = $(if $(findstring windows,$(1)),-Wl$(comma)--out-implib$(comma)$(2).lib,$(if $(findstring darwin,$(1)),-Wl$(comma)-install_name$(comma)@rpath/$$id.dylib))
comma := ,
# $(call exported_binaries,FMI_VERSION,PLATFORMS,FLAGS): each platform's library into
# $(EXP_BUILD)/bin/FMI_VERSION/<Model>/PLATFORM/<id>.EXT ($$id: the modelIdentifier)
exported_binaries = $(foreach p,$(2),mkdir -p $(EXP_BUILD)/bin/$(1)/$*/$(p) && \
  $(ZIG) -target $(TARGET_$(p)) $(EXP_ZIG_FLAGS) $(3) -shared -isystem $(FMI_INC) \
    $(call exp_link,$(p),$(EXP_BUILD)/bin/$(1)/$*/$(p)/$$id) -o $(EXP_BUILD)/bin/$(1)/$*/$(p)/$$id.$(call EXT,$(p)) \
    $(EXPORTED)/$(1)/$*/sources/*.c -lm &&) true
# $(call exported_copy,FMI_VERSION,BUILT_PLATFORM,FOLDER): binaries/FOLDER/<id>.EXT of the FMU
exported_copy = mkdir -p $(EXP_BUILD)/$(1)/$*/binaries/$(3) && \
  cp $(EXP_BUILD)/bin/$(1)/$*/$(2)/$$id.$(call EXT,$(2)) $(EXP_BUILD)/$(1)/$*/binaries/$(3)/

# $(call exported_fmu,FMI_VERSION,PLATFORMS,FLAGS,COPY): build $@ from fmus/exported/FMI_VERSION/$*
define exported_fmu
	@rm -rf $(EXP_BUILD)/$(1)/$* $(EXP_BUILD)/bin/$(1)/$* && mkdir -p $(EXP_BUILD)/$(1)/$* $(dir $@)
	cp -r $(EXPORTED)/$(1)/$*/. $(EXP_BUILD)/$(1)/$*/
	id=$(call EXP_ID,$(EXPORTED)/$(1)/$*) && test -n "$$id" && \
	  $(call exported_binaries,$(1),$(2),$(3)) && $(4)
	$(call ZIP,$@,$(EXP_BUILD)/$(1)/$*)
endef

EXP_COPY3 = $(foreach p,$(PLATFORMS3),$(call exported_copy,fmi3,$(p),$(p)) &&) true
EXP_COPY2 = $(call exported_copy,fmi2,x86_64-linux,linux64) && $(call exported_copy,fmi2,x86_64-windows,win64) && \
  mkdir -p $(EXP_BUILD)/fmi2/$*/binaries/darwin64 && \
  $(PY) tools/lipo.py $(EXP_BUILD)/fmi2/$*/binaries/darwin64/$$id.dylib \
    $(EXP_BUILD)/bin/fmi2/$*/x86_64-darwin/$$id.dylib $(EXP_BUILD)/bin/fmi2/$*/aarch64-darwin/$$id.dylib

# $(DATE_STAMP): the archives carry that date (tools/fmu_zip.py --date), so a new one rezips them.
EXP_DEPS := $(EXPORTED)/manifest.json fmus/exported.mk tools/fmu_zip.py tools/lipo.py $(STAMP) $(DATE_STAMP)

$(EXP_DIST)/fmi3/%.fmu: $(EXPORTED)/fmi3/%/modelDescription.xml $(EXP_DEPS) | $(ZIG_BIN) $(ZIG_LIBCS)
	$(call exported_fmu,fmi3,$(PLATFORMS3),$(EXP_FMI3_FLAGS),$(EXP_COPY3))

$(EXP_DIST)/%.fmu: $(EXPORTED)/fmi2/%/modelDescription.xml $(EXP_DEPS) | $(ZIG_BIN) $(ZIG_LIBCS)
	$(call exported_fmu,fmi2,$(EXP_FMI2),,$(EXP_COPY2))

export: $(DEV_STAMP)
	exporter=$$(PYTHON=$(abspath $(PY)) tools/build_exporter.sh) && \
	  $(PY) tools/export_fmus.py "$$exporter"
	$(MAKE) exported

export-check: $(DEV_STAMP)
	exporter=$$(PYTHON=$(abspath $(PY)) tools/build_exporter.sh) && \
	  $(PY) tools/export_fmus.py "$$exporter" --check
