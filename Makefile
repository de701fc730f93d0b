# AFTC co-simulation: set-up, FMU build, tests, documentation, wheel.
# `make run` and `make test` do all set-up themselves on a fresh machine.
# Two jobs at a time unless the command line says otherwise (`make -j1`, `make -j8`).
MAKEFLAGS += -j2
# The venv's modules are compiled when first imported, not all at install (that would add
# seconds to the first run): Python must be allowed to keep what it compiled.
unexport PYTHONDONTWRITEBYTECODE

PYTHON  ?= python3.11
VENV    := .venv
PY      := $(VENV)/bin/python
STAMP   := $(VENV)/.installed
DEV_STAMP := $(VENV)/.installed-dev
# Every FMU: one folder fmus/<Model>/ with model.toml and model.c, listed in fmus/models.txt.
PLANTS  := $(shell sed -n 's/^plant[[:space:]]\{1,\}//p' fmus/models.txt)
CONTROLLERS := $(shell sed -n 's/^controller[[:space:]]\{1,\}//p' fmus/models.txt)
MODELS  := $(PLANTS) $(CONTROLLERS)

CC      ?= gcc
CFLAGS  := -std=c99 -O2 -fPIC -Wall -Wextra -Werror -pedantic
ASFLAGS := -std=c99 -O1 -g -fno-omit-frame-pointer -fsanitize=address,undefined -fno-sanitize-recover=undefined -Wall -Wextra -Werror

BUILD   ?= fmus/build
DIST    ?= fmus/dist
FMUS    := $(MODELS:%=$(DIST)/%.fmu) $(MODELS:%=$(DIST)/fmi3/%.fmu)
FUZZERS := $(MODELS:%=$(BUILD)/asan/fuzz_%)
# An FMU is one translation unit, fmus/common/fmu2.c, which includes the rest (fmus/README.md).
COMMON  := fmus/common/fmu2.c fmus/common/fmi2_glue.c fmus/common/instance.c fmus/common/dop853.c fmus/common/dop853_tableau.h fmus/common/model.h \
           fmus/common/arm.h fmus/common/fmi2Functions.h
COMMON3 := fmus/common/fmu3.c fmus/common/fmi3_glue.c fmus/common/instance.c fmus/common/dop853.c fmus/common/dop853_tableau.h fmus/common/model.h \
           fmus/common/arm.h
# What the controller FMUs share: the sample clock, the nominal arm, the ISM law (fmus/README.md).
CONTROL := $(wildcard fmus/control/*.h)
GEN      = $(BUILD)/$*/gen
# generationDateAndTime: the date of the last commit that changed what the FMUs are built from
# (FMU_INPUTS): a commit that changes none of them rebuilds no FMU.
FMU_INPUTS := fmus Makefile pyproject.toml
GEN_DATE := $(shell TZ=UTC git log -1 --format=%cd --date=format-local:%Y-%m-%dT%H:%M:%SZ -- $(FMU_INPUTS) 2>/dev/null)
DATE_STAMP := $(BUILD)/generation-date
FMU_INC  = -Ifmus/common -Ifmus/control -I$(GEN) -Ifmus/$* -isystem $(FMI_INC)
FMU_CFLAGS := $(CFLAGS) -fvisibility=hidden

# Every FMU binary is built by zig's C compiler (`ziglang`, pinned in requirements.lock), the
# one compiler for every platform: the same bytes on every machine, Linux against glibc 2.17,
# macOS 11 or later. FMI 3.0 platform folder -> zig target and file extension (fmus/README.md).
# zig is installed once per machine, outside the checkout: zig keeps the C libraries it builds
# (the Windows one takes a minute or more) under the path of its installation, so every clone
# and worktree that uses this one finds them built.
ZIG_VERSION := $(shell sed -n 's/^ziglang==//p' requirements.lock)
ZIG_HOME ?= $(HOME)/.cache/aftc-cosim/ziglang-$(ZIG_VERSION)
ZIG_BIN  := $(ZIG_HOME)/ziglang/zig
ZIG      = $(ZIG_BIN) cc
# -fno-math-errno: no libm call sets errno, so clang fuses sin and cos of one angle into one
# sincos call and inlines sqrt; no result changes (the FMUs never read errno).
ZIG_FLAGS := $(FMU_CFLAGS) -ffp-contract=off -fno-math-errno -s
PLATFORMS3 := x86_64-linux aarch64-linux x86_64-windows x86_64-darwin aarch64-darwin
TARGET_x86_64-linux   := x86_64-linux-gnu.2.17
TARGET_aarch64-linux  := aarch64-linux-gnu.2.17
TARGET_x86_64-windows := x86_64-windows-gnu
TARGET_x86_64-darwin  := x86_64-macos.11.0
TARGET_aarch64-darwin := aarch64-macos.11.0
EXT = $(if $(findstring windows,$(1)),dll,$(if $(findstring darwin,$(1)),dylib,so))
# The import library zig writes next to a DLL is named per model (parallel builds share the
# folder); a macOS library names itself @rpath/<Model>.dylib, not the path it was built at.
LINK_dll   = -Wl,--out-implib,$(@:.dll=.lib)
LINK_dylib = -Wl,-install_name,@rpath/$(notdir $@)
LINK_so    =
BIN      := $(BUILD)/bin
DRIVERS := $(BUILD)/driver/fmi_driver $(BUILD)/driver/fmi_driver.exe $(BUILD)/driver/fmi_driver-aarch64
KERNEL  := python/cosim/engine/_kernel$(shell $(PYTHON) -c "import sysconfig; print(sysconfig.get_config_var('EXT_SUFFIX'))")

.PHONY: all venv dev fmus docs models-doc wheel drivers interop kernel asan run images test test-fast paper benchmarks clean FORCE

all: fmus kernel

.SECONDARY:

venv: $(STAMP)

# The venv with what the tests, the documentation and the wheel need too.
dev: $(DEV_STAMP)

# uv (pinned, from PyPI) installs the locked packages: it takes seconds where pip takes
# half a minute, and installs exactly what the lock says. It does not compile modules at
# install: Python compiles a module when it is first imported.
UV      := $(VENV)/bin/uv
UV_PIN  := uv==0.13.8

# What `cosim` needs to run (requirements.lock), and the package itself, editable.
$(STAMP): requirements.lock pyproject.toml
	@command -v $(PYTHON) >/dev/null || { echo "error: $(PYTHON) not found (the project needs Python 3.11)"; exit 2; }
	[ -x $(UV) ] || { $(PYTHON) -m venv $(VENV) && $(PY) -m pip install --quiet --disable-pip-version-check $(UV_PIN); }
	$(UV) pip install --quiet --python $(PY) -r requirements.lock
	$(UV) pip install --quiet --python $(PY) --no-deps --no-build-isolation -e .
	touch $@

# What the tests, the documentation site and the wheel add (requirements-dev.lock).
$(DEV_STAMP): requirements-dev.lock $(STAMP)
	$(UV) pip install --quiet --python $(PY) -r requirements-dev.lock
	touch $@

# zig for the FMUs (see ZIG_HOME), from the same locked wheel; installed beside and renamed, so
# that two clones building at once never see half of it.
$(ZIG_BIN): | $(STAMP)
	rm -rf $(ZIG_HOME).$$$$ && $(UV) pip install --quiet --python $(PY) --target $(ZIG_HOME).$$$$ ziglang==$(ZIG_VERSION) \
	  && { mv -T $(ZIG_HOME).$$$$ $(ZIG_HOME) 2>/dev/null || rm -rf $(ZIG_HOME).$$$$; }
	touch $@

# fmpy ships the standard FMI headers in its c-code folder: the FMI 2.0 type headers (the
# function declarations are fmus/common/fmi2Functions.h) and the FMI 3.0 headers.
# Asked of the venv's Python once, when a recipe first needs it (after the venv is built).
FMI_INC = $(eval FMI_INC := $(shell $(PY) -c "import fmpy, os; print(os.path.join(os.path.dirname(fmpy.__file__), 'c-code'))"))$(FMI_INC)

fmus: $(FMUS)
	@echo "fmus: built FMI 2.0 linux64 win64 darwin64, FMI 3.0 $(PLATFORMS3)"

# The variable tables of docs/models.md, rewritten from fmus/*/model.toml.
models-doc: $(STAMP)
	$(PY) -m fmus.generate docs docs/models.md $(MODELS:%=fmus/%)

# The documentation site: docs/ by Sphinx (docs/conf.py) into docs/_build/html, warnings as errors.
docs: $(DEV_STAMP) kernel
	$(VENV)/bin/sphinx-build -q -W --keep-going -b html docs docs/_build/html

# A wheel with the kernel, every FMU and the scenarios (setup.py), in dist/; `auditwheel show`
# names its manylinux tag.
wheel: $(DEV_STAMP)
	$(PY) -m pip wheel --quiet --no-deps --no-build-isolation --wheel-dir dist .
	$(VENV)/bin/auditwheel show dist/aftc_cosim-*.whl

# The master's compiled inner loop of FMU calls (python/cosim/engine/kernel.py), built by the
# package's build backend (setup.py) as pip installs the package; rebuilt here when it changes.
kernel: $(KERNEL)

$(KERNEL): python/cosim/engine/kernel.c python/cosim/engine/text.c setup.py $(STAMP)
	$(PY) setup.py --quiet build_ext --inplace
	touch $@

# config.h, variables.c and modelDescription.xml, written from the model's table.
$(BUILD)/%/gen/config.h $(BUILD)/%/gen/variables.c $(BUILD)/%/gen/modelDescription.xml \
$(BUILD)/%/gen/fmi3/modelDescription.xml $(BUILD)/%/gen/fmi3/buildDescription.xml: \
    fmus/%/model.toml fmus/fmus.toml pyproject.toml $(wildcard fmus/generate/*.py) $(DATE_STAMP) $(STAMP)
	$(PY) -m fmus.generate build fmus/$* $(GEN) $(GEN_DATE)

# Rewritten only when that date changes.
$(DATE_STAMP): FORCE
	@mkdir -p $(dir $@)
	@echo '$(GEN_DATE)' | cmp -s - $@ || echo '$(GEN_DATE)' > $@

# zig builds a platform's C library the first time it links for it (Windows': a minute on 2
# cores): once per platform, in a job of its own, before the binaries that need it, so that no
# other job holds a slot of `make -j` waiting for it. (A macOS library exporting nothing
# crashes zig's linker: the one function is exported.)
ZIG_LIBCS := $(PLATFORMS3:%=$(BUILD)/zig/%.built)
define libc_rule
$(BUILD)/zig/$(1).built: $(STAMP) $(ZIG_BIN)
	@mkdir -p $$(dir $$@)
	@printf '__attribute__((visibility("default"))) int libc_built(void);\nint libc_built(void) { return 0; }\n' \
	  > $(BUILD)/zig/$(1).c
	$$(ZIG) -target $(TARGET_$(1)) $$(ZIG_FLAGS) -shared -o $(BUILD)/zig/$(1).$(call EXT,$(1)) $(BUILD)/zig/$(1).c -lm
	@touch $$@
endef
$(foreach p,$(PLATFORMS3),$(eval $(call libc_rule,$(p))))

# $(call binary_rule,FMI,PLATFORM,TRANSLATION_UNIT,COMMON): one model's binary for one platform.
define binary_rule
$(BIN)/$(1)/$(2)/%.$(call EXT,$(2)): fmus/%/model.c $(BUILD)/%/gen/config.h $(BUILD)/%/gen/variables.c $(4) $(CONTROL) $(STAMP) | $(ZIG_BIN) $(BUILD)/zig/$(2).built
	@mkdir -p $$(dir $$@)
	$$(ZIG) -target $(TARGET_$(2)) $$(ZIG_FLAGS) -shared $$(FMU_INC) $$(LINK_$(call EXT,$(2))) -o $$@ fmus/common/$(3) -lm
endef
$(foreach p,$(PLATFORMS3),$(eval $(call binary_rule,fmi2,$(p),fmu2.c,$(COMMON))))
$(foreach p,$(PLATFORMS3),$(eval $(call binary_rule,fmi3,$(p),fmu3.c,$(COMMON3))))

# FMI 2.0 darwin64: one universal library, the x86_64 and arm64 builds (tools/lipo.py).
$(BIN)/fmi2/darwin64/%.dylib: $(BIN)/fmi2/x86_64-darwin/%.dylib $(BIN)/fmi2/aarch64-darwin/%.dylib tools/lipo.py
	@mkdir -p $(dir $@)
	$(PY) tools/lipo.py $@ $(filter %.dylib,$^)

# The archive: sorted entries with one date and fixed permissions (tools/fmu_zip.py).
ZIP = $(PY) tools/fmu_zip.py $(1) $(2) --date $(GEN_DATE)
FMI2_PLATFORMS := linux64:x86_64-linux:so win64:x86_64-windows:dll darwin64:darwin64:dylib
# $(call copy_binaries,FMU_FOLDER,FMI,FOLDER:BUILT:EXT...): binaries/FOLDER/<Model>.EXT
copy_binaries = $(foreach p,$(3),mkdir -p $(1)/binaries/$(word 1,$(subst :, ,$(p))) && \
  cp $(BIN)/$(2)/$(word 2,$(subst :, ,$(p)))/$*.$(word 3,$(subst :, ,$(p))) $(1)/binaries/$(word 1,$(subst :, ,$(p)))/ &&) true
FMI3_PLATFORMS = $(foreach p,$(PLATFORMS3),$(p):$(p):$(call EXT,$(p)))

$(DIST)/%.fmu: $(foreach p,$(FMI2_PLATFORMS),$(BIN)/fmi2/$(word 2,$(subst :, ,$(p)))/%.$(word 3,$(subst :, ,$(p)))) \
               $(BUILD)/%/gen/modelDescription.xml tools/fmu_zip.py
	@rm -rf $(BUILD)/fmi2/$*
	@mkdir -p $(DIST) $(BUILD)/fmi2/$*/sources
	$(call copy_binaries,$(BUILD)/fmi2/$*,fmi2,$(FMI2_PLATFORMS))
	cp $(GEN)/modelDescription.xml $(BUILD)/fmi2/$*/modelDescription.xml
	cp $(COMMON) $(CONTROL) fmus/$*/model.c $(GEN)/config.h $(GEN)/variables.c \
	   $(FMI_INC)/fmi2FunctionTypes.h $(FMI_INC)/fmi2TypesPlatform.h $(BUILD)/fmi2/$*/sources/
	$(call ZIP,$@,$(BUILD)/fmi2/$*)

# FMI 3.0 twins: the same model through fmus/common/fmu3.c, in fmus/dist/fmi3/.
$(DIST)/fmi3/%.fmu: $(foreach p,$(PLATFORMS3),$(BIN)/fmi3/$(p)/%.$(call EXT,$(p))) \
                    $(BUILD)/%/gen/fmi3/modelDescription.xml $(BUILD)/%/gen/fmi3/buildDescription.xml tools/fmu_zip.py
	@rm -rf $(BUILD)/fmi3/$*
	@mkdir -p $(DIST)/fmi3 $(BUILD)/fmi3/$*/sources
	$(call copy_binaries,$(BUILD)/fmi3/$*,fmi3,$(FMI3_PLATFORMS))
	cp $(GEN)/fmi3/modelDescription.xml $(BUILD)/fmi3/$*/modelDescription.xml
	cp $(COMMON3) $(CONTROL) fmus/$*/model.c $(GEN)/config.h $(GEN)/variables.c $(GEN)/fmi3/buildDescription.xml \
	   $(FMI_INC)/fmi3Functions.h $(FMI_INC)/fmi3FunctionTypes.h $(FMI_INC)/fmi3PlatformTypes.h \
	   $(BUILD)/fmi3/$*/sources/
	$(call ZIP,$@,$(BUILD)/fmi3/$*)

# tests/driver/fmi_driver.c: loads an FMU binary itself, built for this machine (the C
# compiler), for Windows (run under Wine) and for aarch64 Linux (run under qemu-aarch64 with the
# Debian package libc6-arm64-cross: an FMU library needs the target's glibc to load, so the
# driver cannot be a static musl program).
DRIVER_FLAGS := -std=c99 -O2 -Wall -Wextra -Werror -pedantic
drivers: $(DRIVERS)

$(BUILD)/driver/fmi_driver: tests/driver/fmi_driver.c $(STAMP)
	@mkdir -p $(dir $@)
	$(CC) $(DRIVER_FLAGS) -isystem $(FMI_INC) -o $@ $< -ldl

$(BUILD)/driver/fmi_driver.exe: tests/driver/fmi_driver.c $(STAMP) | $(ZIG_BIN) $(BUILD)/zig/x86_64-windows.built
	@mkdir -p $(dir $@)
	$(ZIG) -target $(TARGET_x86_64-windows) $(DRIVER_FLAGS) -s -isystem $(FMI_INC) -o $@ $<

$(BUILD)/driver/fmi_driver-aarch64: tests/driver/fmi_driver.c $(STAMP) | $(ZIG_BIN) $(BUILD)/zig/aarch64-linux.built
	@mkdir -p $(dir $@)
	$(ZIG) -target $(TARGET_aarch64-linux) $(DRIVER_FLAGS) -s -isystem $(FMI_INC) -o $@ $< -ldl

# A third importer for the cross-importer comparison: fmi-sim 0.7.0 from crates.io, built once
# (5 to 30 minutes; its bindgen step needs the Debian package libclang-dev) into a cache outside
# the repository. The test suite uses it whenever it is there.
FMI_SIM_CACHE ?= $(HOME)/.cache/aftc-cosim/fmi-sim-0.7.0
FMI_SIM := $(FMI_SIM_CACHE)/bin/fmi-sim

interop: $(DEV_STAMP) fmus $(FMI_SIM)
	FMI_SIM=$(FMI_SIM) $(VENV)/bin/pytest -q -s tests/test_fmu_interop.py tests/test_fmu_libcosim.py

$(FMI_SIM):
	@command -v cargo >/dev/null || { echo "error: cargo not found (rustup or the Debian package cargo)"; exit 2; }
	@[ -n "$$(ls /usr/lib/llvm-*/lib/libclang.so /usr/lib/llvm-*/lib/libclang-[0-9]*.so 2>/dev/null)" ] || { echo "error: libclang not found: apt-get install libclang-dev"; exit 2; }
	cargo install fmi-sim --version 0.7.0 --locked --root $(FMI_SIM_CACHE)

# Sanitizer builds: a randomized FMI call-sequence driver linked with each model.
asan: $(FUZZERS)

$(BUILD)/asan/fuzz_%: tests/fuzz/fmi_fuzz.c fmus/%/model.c $(BUILD)/%/gen/config.h $(BUILD)/%/gen/variables.c $(COMMON) $(CONTROL)
	@mkdir -p $(dir $@)
	$(CC) $(ASFLAGS) $(FMU_INC) -o $@ tests/fuzz/fmi_fuzz.c fmus/common/fmu2.c -lm

# The first run: the venv (runtime packages only), the kernel, and the FMUs
# scenarios/section5.yaml names, with this machine's binary only (fmus/build/host/): the other
# platforms' C libraries take zig a minute to build on a fresh machine. `make fmus` builds the
# archives with every platform's binary; named FMUs are found in fmus/dist/ first.
RUN_SCENARIO := scenarios/section5.yaml
RUN_MODELS := $(shell sed -n 's/^ *fmu: *\([A-Za-z0-9_]*\)\( .*\)\{0,1\}$$/\1/p' $(RUN_SCENARIO))
# This machine as FMI2_PLATFORMS names it (FOLDER:BUILT:EXT), where the build makes its binary.
HOST_ID := $(shell uname -s)-$(shell uname -m)
HOST_FMI2 := $(patsubst $(HOST_ID):%,%,$(filter $(HOST_ID):%,Linux-x86_64:linux64:x86_64-linux:so))
HOST_WORDS := $(subst :, ,$(HOST_FMI2))
RUN_DIR := $(if $(HOST_FMI2),$(BUILD)/host,$(DIST))
RUN_FMUS := $(RUN_MODELS:%=$(RUN_DIR)/%.fmu)

run: $(STAMP) kernel $(RUN_FMUS)
	COSIM_FMU_PATH=$(RUN_DIR) $(VENV)/bin/cosim run $(RUN_SCENARIO) --out results/section5

# An FMI 2.0 archive with this machine's binary only.
$(BUILD)/host/%.fmu: $(BIN)/fmi2/$(word 2,$(HOST_WORDS))/%.$(word 3,$(HOST_WORDS)) \
                     $(BUILD)/%/gen/modelDescription.xml tools/fmu_zip.py
	@rm -rf $(BUILD)/host/$*
	@mkdir -p $(BUILD)/host/$*
	$(call copy_binaries,$(BUILD)/host/$*,fmi2,$(HOST_FMI2))
	cp $(GEN)/modelDescription.xml $(BUILD)/host/$*/modelDescription.xml
	$(call ZIP,$@,$(BUILD)/host/$*)

# The front page's picture: `cosim plot` of `make run`'s results (committed: about 100 kB).
images: docs/images/section5.png

docs/images/section5.png: run
	@mkdir -p $(dir $@)
	$(VENV)/bin/cosim plot results/section5 --signals q tau gamma e --out $@

# The test suite on two processes (pytest-xdist), then the docstrings' examples as doctests.
test: $(DEV_STAMP) fmus kernel asan drivers
	$(VENV)/bin/pytest -q -n 2
	$(VENV)/bin/pytest -q --doctest-modules python/cosim

# The edit loop: every package's tests but the slow ones and those needing external FMU tools,
# on two processes (pytest-xdist).
test-fast: $(DEV_STAMP) fmus kernel
	$(VENV)/bin/pytest -q -n 2 -m "not slow and not fmu_tools"

paper: $(STAMP) fmus kernel
	$(PY) -m cosim.aftc.paper --out reports/paper --scenarios scenarios

benchmarks: $(DEV_STAMP) fmus kernel
	$(PY) benchmarks/master_overhead.py
	$(PY) benchmarks/whole_run.py
	$(PY) benchmarks/robustness_fmu.py

clean:
	rm -rf $(BUILD) $(DIST) $(KERNEL) build results dist docs/_build docs/api/generated

# The FMUs exported from modelica/AFTC by rumoca: make exported, make export.
include fmus/exported.mk
