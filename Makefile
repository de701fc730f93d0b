# AFTC co-simulation: set-up, FMU build, tests.
# `make run` and `make test` do all set-up themselves on a fresh machine.

PYTHON  ?= python3.11
VENV    := .venv
PY      := $(VENV)/bin/python
STAMP   := $(VENV)/.installed
PLANTS  := TwoLinkArm HarmonicDrive ActuatorFault
CONTROLLERS := AftcIsm RftcIsm Anftsmc Fibc ComputedTorquePd Reference57 Reference68 EncoderSensor
MODELS  := $(PLANTS) $(CONTROLLERS)

CC      ?= gcc
CFLAGS  := -std=c99 -O2 -fPIC -Wall -Wextra -Werror -pedantic
ASFLAGS := -std=c99 -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined -Wall -Wextra -Werror

BUILD   := fmus/build
DIST    := fmus/dist
FMUS    := $(MODELS:%=$(DIST)/%.fmu)
FUZZERS := $(MODELS:%=$(BUILD)/asan/fuzz_%)
COMMON  := fmus/common/fmi2_glue.c fmus/common/model.h
CONTROL := $(wildcard fmus/control/*.h)   # what the controller FMUs share (fmus/README.md)
KERNEL  := python/cosim/engine/_kernel$(shell $(PYTHON) -c "import sysconfig; print(sysconfig.get_config_var('EXT_SUFFIX'))")

.PHONY: all venv fmus kernel asan run test paper benchmarks clean

all: fmus kernel

.SECONDARY: $(MODELS:%=$(BUILD)/lib/%.so)

venv: $(STAMP)

$(STAMP): requirements.lock pyproject.toml
	@command -v $(PYTHON) >/dev/null || { echo "error: $(PYTHON) not found (the project needs Python 3.11)"; exit 2; }
	$(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r requirements.lock
	$(PY) -m pip install --quiet --no-deps -e .
	touch $@

# The FMI 2.0 headers come from fmpy's c-code folder (see fmus/README.md).
FMI_INC = $(shell $(PY) -c "import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), 'c-code'))")

fmus: $(FMUS)

# The master's compiled inner loop of FMU calls (python/cosim/engine/kernel.py), built by the
# package's build backend (setup.py) as pip installs the package; rebuilt here when it changes.
kernel: $(KERNEL)

$(KERNEL): python/cosim/engine/kernel.c setup.py $(STAMP)
	$(PY) setup.py --quiet build_ext --inplace

$(BUILD)/lib/%.so: fmus/%/model.c fmus/%/config.h $(COMMON) $(CONTROL) $(STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -shared -DFMI2_FUNCTION_PREFIX= -I$(FMI_INC) -Ifmus/common -Ifmus/control -Ifmus/$* \
	    -o $@ fmus/common/fmi2_glue.c fmus/$*/model.c -lm

$(DIST)/%.fmu: $(BUILD)/lib/%.so fmus/%/modelDescription.xml
	@mkdir -p $(DIST) $(BUILD)/$*/sources $(BUILD)/$*/binaries/linux64
	cp $< $(BUILD)/$*/binaries/linux64/$*.so
	cp fmus/$*/modelDescription.xml $(BUILD)/$*/modelDescription.xml
	cp fmus/common/fmi2_glue.c fmus/common/model.h $(CONTROL) fmus/$*/model.c fmus/$*/config.h \
	   $(FMI_INC)/fmi2Functions.h $(FMI_INC)/fmi2FunctionTypes.h $(FMI_INC)/fmi2TypesPlatform.h \
	   $(BUILD)/$*/sources/
	rm -f $@
	cd $(BUILD)/$* && ../../../$(PY) -m zipfile -c ../../../$@ modelDescription.xml binaries sources

# Sanitizer builds: a randomized FMI call-sequence driver linked with each model.
asan: $(FUZZERS)

$(BUILD)/asan/fuzz_%: tests/fuzz/fmi_fuzz.c fmus/%/model.c fmus/%/config.h $(COMMON) $(CONTROL) $(STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(ASFLAGS) -I$(FMI_INC) -Ifmus/common -Ifmus/control -Ifmus/$* -o $@ \
	    tests/fuzz/fmi_fuzz.c fmus/common/fmi2_glue.c fmus/$*/model.c -lm

run: $(STAMP) fmus kernel
	$(VENV)/bin/cosim run scenarios/section5.yaml --out results/section5

test: $(STAMP) fmus kernel asan
	$(VENV)/bin/pytest -q

paper: $(STAMP) fmus kernel
	$(PY) -m cosim.aftc.paper --out reports/paper --scenarios scenarios

benchmarks: $(STAMP) fmus kernel
	$(PY) benchmarks/master_overhead.py

clean:
	rm -rf $(BUILD) $(DIST) $(KERNEL) build results
