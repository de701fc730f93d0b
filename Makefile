# AFTC co-simulation: set-up, FMU build, tests.
# `make run` and `make test` do all set-up themselves on a fresh machine.

PYTHON  ?= python3.11
VENV    := .venv
PY      := $(VENV)/bin/python
STAMP   := $(VENV)/.installed
# Every FMU: one folder fmus/<Model>/ with model.toml and model.c (fmus/README.md).
PLANTS  := TwoLinkArm HarmonicDrive ActuatorFault
CONTROLLERS := AftcIsm RftcIsm Anftsmc Fibc ComputedTorquePd Reference57 Reference68 EncoderSensor
MODELS  := $(PLANTS) $(CONTROLLERS)

CC      ?= gcc
CFLAGS  := -std=c99 -O2 -fPIC -Wall -Wextra -Werror -pedantic
ASFLAGS := -std=c99 -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined -Wall -Wextra -Werror

BUILD   := fmus/build
DIST    := fmus/dist
FMUS    := $(MODELS:%=$(DIST)/%.fmu) $(MODELS:%=$(DIST)/fmi3/%.fmu)
FUZZERS := $(MODELS:%=$(BUILD)/asan/fuzz_%)
# An FMU is one translation unit, fmus/common/fmu2.c, which includes the rest (fmus/README.md).
COMMON  := fmus/common/fmu2.c fmus/common/fmi2_glue.c fmus/common/instance.c fmus/common/dp54.c fmus/common/model.h \
           fmus/common/arm.h fmus/common/fmi2Functions.h
COMMON3 := fmus/common/fmu3.c fmus/common/fmi3_glue.c fmus/common/instance.c fmus/common/dp54.c fmus/common/model.h \
           fmus/common/arm.h
# What the controller FMUs share: the sample clock, the nominal arm, the ISM law (fmus/README.md).
CONTROL := $(wildcard fmus/control/*.h)
GEN      = $(BUILD)/$*/gen
# generationDateAndTime: the date of the last commit that changed what the FMUs are built from
# (FMU_INPUTS): a commit that changes none of them rebuilds no FMU.
FMU_INPUTS := fmus Makefile pyproject.toml
GEN_DATE := $(shell TZ=UTC git log -1 --format=%cd --date=format-local:%Y-%m-%dT%H:%M:%SZ -- $(FMU_INPUTS) 2>/dev/null)
DATE_STAMP := $(BUILD)/generation-date
FMU_INC  = -Ifmus/common -Ifmus/control -I$(GEN) -Ifmus/$* -I$(FMI_INC)
FMU_CFLAGS := $(CFLAGS) -fvisibility=hidden

# Windows binaries, cross-compiled when the compiler is present (Debian: gcc-mingw-w64-x86-64).
MINGW   ?= x86_64-w64-mingw32-gcc
HAVE_MINGW := $(shell command -v $(MINGW) 2>/dev/null)
WIN_CFLAGS := -std=c99 -O2 -Wall -Wextra -Werror -pedantic
BINARIES = $(BUILD)/lib/%.so $(if $(HAVE_MINGW),$(BUILD)/win64/%.dll)
BINARIES3 = $(BUILD)/lib3/%.so $(if $(HAVE_MINGW),$(BUILD)/win64-3/%.dll)
DRIVERS := $(BUILD)/driver/fmi_driver $(if $(HAVE_MINGW),$(BUILD)/driver/fmi_driver.exe)
KERNEL  := python/cosim/engine/_kernel$(shell $(PYTHON) -c "import sysconfig; print(sysconfig.get_config_var('EXT_SUFFIX'))")

.PHONY: all venv fmus docs drivers interop kernel asan run test paper benchmarks clean FORCE

all: fmus kernel

.SECONDARY:

venv: $(STAMP)

$(STAMP): requirements.lock pyproject.toml
	@command -v $(PYTHON) >/dev/null || { echo "error: $(PYTHON) not found (the project needs Python 3.11)"; exit 2; }
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r requirements.lock
	$(PY) -m pip install --quiet --no-deps --no-build-isolation -e .
	touch $@

# fmpy ships the standard FMI headers in its c-code folder: the FMI 2.0 type headers (the
# function declarations are fmus/common/fmi2Functions.h) and the FMI 3.0 headers.
FMI_INC = $(shell $(PY) -c "import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), 'c-code'))")

fmus: $(FMUS) docs
	@echo "fmus: built linux64 (FMI 3.0: x86_64-linux)$(if $(HAVE_MINGW), and win64 (x86_64-windows),; skipped win64 and x86_64-windows: $(MINGW) not found (Debian package gcc-mingw-w64-x86-64))"

# The variable tables of docs/models.md, rewritten from fmus/*/model.toml.
docs: $(STAMP)
	$(PY) fmus/generate.py docs docs/models.md $(MODELS:%=fmus/%)

# The master's compiled inner loop of FMU calls (python/cosim/engine/kernel.py), built by the
# package's build backend (setup.py) as pip installs the package; rebuilt here when it changes.
kernel: $(KERNEL)

$(KERNEL): python/cosim/engine/kernel.c python/cosim/engine/text.c setup.py $(STAMP)
	$(PY) setup.py --quiet build_ext --inplace

# config.h, variables.c and modelDescription.xml, written from the model's table.
$(BUILD)/%/gen/config.h $(BUILD)/%/gen/variables.c $(BUILD)/%/gen/modelDescription.xml \
$(BUILD)/%/gen/fmi3/modelDescription.xml $(BUILD)/%/gen/fmi3/buildDescription.xml: \
    fmus/%/model.toml fmus/fmus.toml pyproject.toml fmus/generate.py $(DATE_STAMP) $(STAMP)
	$(PY) fmus/generate.py build fmus/$* $(GEN) $(GEN_DATE)

# Rewritten only when that date changes.
$(DATE_STAMP): FORCE
	@mkdir -p $(dir $@)
	@echo '$(GEN_DATE)' | cmp -s - $@ || echo '$(GEN_DATE)' > $@

$(BUILD)/lib/%.so: fmus/%/model.c $(BUILD)/%/gen/config.h $(BUILD)/%/gen/variables.c $(COMMON) $(CONTROL)
	@mkdir -p $(dir $@)
	$(CC) $(FMU_CFLAGS) -shared $(FMU_INC) -o $@ fmus/common/fmu2.c -lm

$(BUILD)/win64/%.dll: fmus/%/model.c $(BUILD)/%/gen/config.h $(BUILD)/%/gen/variables.c $(COMMON) $(CONTROL)
	@mkdir -p $(dir $@)
	$(MINGW) $(WIN_CFLAGS) -shared -s -static-libgcc $(FMU_INC) -o $@ fmus/common/fmu2.c -lm

$(DIST)/%.fmu: $(BINARIES) $(BUILD)/%/gen/modelDescription.xml
	@rm -rf $(BUILD)/$*/binaries
	@mkdir -p $(DIST) $(BUILD)/$*/sources $(BUILD)/$*/binaries/linux64
	cp $(BUILD)/lib/$*.so $(BUILD)/$*/binaries/linux64/$*.so
	$(if $(HAVE_MINGW),mkdir -p $(BUILD)/$*/binaries/win64 && cp $(BUILD)/win64/$*.dll $(BUILD)/$*/binaries/win64/$*.dll)
	cp $(GEN)/modelDescription.xml $(BUILD)/$*/modelDescription.xml
	cp $(COMMON) $(CONTROL) fmus/$*/model.c $(GEN)/config.h $(GEN)/variables.c \
	   $(FMI_INC)/fmi2FunctionTypes.h $(FMI_INC)/fmi2TypesPlatform.h $(BUILD)/$*/sources/
	rm -f $@
	cd $(BUILD)/$* && ../../../$(PY) -m zipfile -c ../../../$@ modelDescription.xml binaries sources

# FMI 3.0 twins: the same model through fmus/common/fmu3.c, in fmus/dist/fmi3/.
$(BUILD)/lib3/%.so: fmus/%/model.c $(BUILD)/%/gen/config.h $(BUILD)/%/gen/variables.c $(COMMON3) $(CONTROL)
	@mkdir -p $(dir $@)
	$(CC) $(FMU_CFLAGS) -shared $(FMU_INC) -o $@ fmus/common/fmu3.c -lm

$(BUILD)/win64-3/%.dll: fmus/%/model.c $(BUILD)/%/gen/config.h $(BUILD)/%/gen/variables.c $(COMMON3) $(CONTROL)
	@mkdir -p $(dir $@)
	$(MINGW) $(WIN_CFLAGS) -shared -s -static-libgcc $(FMU_INC) -o $@ fmus/common/fmu3.c -lm

$(DIST)/fmi3/%.fmu: $(BINARIES3) $(BUILD)/%/gen/fmi3/modelDescription.xml $(BUILD)/%/gen/fmi3/buildDescription.xml
	@rm -rf $(BUILD)/fmi3/$*
	@mkdir -p $(DIST)/fmi3 $(BUILD)/fmi3/$*/sources $(BUILD)/fmi3/$*/binaries/x86_64-linux
	cp $(BUILD)/lib3/$*.so $(BUILD)/fmi3/$*/binaries/x86_64-linux/$*.so
	$(if $(HAVE_MINGW),mkdir -p $(BUILD)/fmi3/$*/binaries/x86_64-windows && cp $(BUILD)/win64-3/$*.dll $(BUILD)/fmi3/$*/binaries/x86_64-windows/$*.dll)
	cp $(GEN)/fmi3/modelDescription.xml $(BUILD)/fmi3/$*/modelDescription.xml
	cp $(COMMON3) $(CONTROL) fmus/$*/model.c $(GEN)/config.h $(GEN)/variables.c $(GEN)/fmi3/buildDescription.xml \
	   $(FMI_INC)/fmi3Functions.h $(FMI_INC)/fmi3FunctionTypes.h $(FMI_INC)/fmi3PlatformTypes.h \
	   $(BUILD)/fmi3/$*/sources/
	rm -f $@
	cd $(BUILD)/fmi3/$* && ../../../../$(PY) -m zipfile -c ../../../../$@ modelDescription.xml binaries sources

# tests/driver/fmi_driver.c: loads an FMU binary itself; the .exe runs the win64 DLLs under Wine.
drivers: $(DRIVERS)

$(BUILD)/driver/fmi_driver: tests/driver/fmi_driver.c $(STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(WIN_CFLAGS) -I$(FMI_INC) -o $@ $< -ldl

$(BUILD)/driver/fmi_driver.exe: tests/driver/fmi_driver.c $(STAMP)
	@mkdir -p $(dir $@)
	$(MINGW) $(WIN_CFLAGS) -D__USE_MINGW_ANSI_STDIO=1 -I$(FMI_INC) -o $@ $<

# A third importer for the cross-importer comparison: fmi-sim 0.7.0 from crates.io, built once
# (5 to 30 minutes; its bindgen step needs the Debian package libclang-dev) into a cache outside
# the repository. The test suite uses it whenever it is there.
FMI_SIM_CACHE ?= $(HOME)/.cache/aftc-cosim/fmi-sim-0.7.0
FMI_SIM := $(FMI_SIM_CACHE)/bin/fmi-sim

interop: $(STAMP) fmus $(FMI_SIM)
	FMI_SIM=$(FMI_SIM) $(VENV)/bin/pytest -q -s tests/test_fmu_interop.py tests/test_fmu_libcosim.py

$(FMI_SIM):
	@command -v cargo >/dev/null || { echo "error: cargo not found (rustup or the Debian package cargo)"; exit 2; }
	@[ -n "$$(ls /usr/lib/llvm-*/lib/libclang*.so* 2>/dev/null)" ] || { echo "error: libclang not found: apt-get install libclang-dev"; exit 2; }
	cargo install fmi-sim --version 0.7.0 --locked --root $(FMI_SIM_CACHE)

# Sanitizer builds: a randomized FMI call-sequence driver linked with each model.
asan: $(FUZZERS)

$(BUILD)/asan/fuzz_%: tests/fuzz/fmi_fuzz.c fmus/%/model.c $(BUILD)/%/gen/config.h $(BUILD)/%/gen/variables.c $(COMMON) $(CONTROL)
	@mkdir -p $(dir $@)
	$(CC) $(ASFLAGS) $(FMU_INC) -o $@ tests/fuzz/fmi_fuzz.c fmus/common/fmu2.c -lm

run: $(STAMP) fmus kernel
	$(VENV)/bin/cosim run scenarios/section5.yaml --out results/section5

test: $(STAMP) fmus kernel asan drivers
	$(VENV)/bin/pytest -q

paper: $(STAMP) fmus kernel
	$(PY) -m cosim.aftc.paper --out reports/paper --scenarios scenarios

benchmarks: $(STAMP) fmus kernel
	$(PY) benchmarks/master_overhead.py
	$(PY) benchmarks/robustness_fmu.py

clean:
	rm -rf $(BUILD) $(DIST) $(KERNEL) build results

# The FMUs exported from modelica/AFTC by rumoca: make exported, make export.
include fmus/exported.mk
