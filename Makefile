# mobman: FMI 2.0 and 3.0 co-simulation units for a mobile manipulator.
# `make demo` builds and runs the paper's scenario; `make test` runs every check.

CARGO ?= cargo
PYTHON ?= python3
VENV := .venv
VPY := $(VENV)/bin/python
FMU_IDS := mobman_plant mobman_controller mobman_trajectory mobman_car_plant mobman_car_controller
RELEASE := target/release
# `make test`'s order (ORDERED=1, see `test`): cargo's later builds wait for the packed FMUs (and
# the ARM tools) instead of racing the cross-builds for target/, fmi-sim's build (outside
# target/) for the FMUs too (beside the release build it made it half as fast); then what
# pytest-platform waits for comes first: the Windows tools, clippy, the crates' docs (they reuse
# clippy's check of the dependencies), and the Rust tests last, beside the last of pytest (run
# last they were the 1 min 13 s pytest-platform waited on, after pytest-core had ended).
# Empty otherwise: `make docs` alone packs no FMU.
AFTER_FMUS = $(if $(ORDERED),| fmus)
AFTER_ARM = $(if $(ORDERED),| fmus arm-tools)
AFTER_WINE = $(if $(ORDERED),| fmus arm-tools wine-tools)
AFTER_LINT = $(if $(ORDERED),| fmus arm-tools wine-tools lint-rust)
AFTER_DOCS = $(if $(ORDERED),| fmus arm-tools wine-tools lint-rust docs-rust)

.PHONY: identification-figure docs docs-site docs-rust all demo demo-fmus build fmus fmus-win fmus-arm fmus-cross ssp model-descriptions drawings test check lint lint-python lint-rust cargo-test pytest pytest-core pytest-arm pytest-platform pytest-quick valgrind bench fuzz references test-quick windows-toolchain wine-tools arm-toolchain arm-tools importer-tools compat wheel venv clean

all: demo

## Build what the demo runs and run the paper's scenario through the FMUs (exact and 3-5 %
## errors): the summary table, the figures, the animation and out/report/report.html (every
## figure, the tables, the spec §5 and §8 checks passed or failed).
demo: demo-fmus venv
	$(VENV)/bin/mobman report

## The demo's part of `make fmus`: the workspace's one release build (the linux64 libraries,
## their packagers, the compiled executor and the identification's library; `make test` builds
## nothing of it again), packed for linux64 only (the win64 and aarch64 cross-builds and the SSPs
## are left to `make fmus`, `make ssp` and `make test`).
demo-fmus: build
	@for id in $(FMU_IDS); do $(RELEASE)/package-$$id fmu --lib-dir $(RELEASE) --out dist || exit 1; \
	  $(RELEASE)/package-$$id fmu --fmi 3 --lib-dir $(RELEASE) --out dist/fmi3 || exit 1; done
	@$(RELEASE)/mobman-scenario --out dist
	@$(RELEASE)/mobman-scenario --out dist/fmi3

## Every crate, release mode: the FMUs' linux64 libraries as shipped (the one release profile:
## optimized, no debug info, symbols stripped), the packagers, the test tools.
build:
	$(CARGO) build --release --workspace

## dist/<modelIdentifier>.fmu (FMI 2.0) and dist/fmi3/<modelIdentifier>.fmu (FMI 3.0, the
## same library) for the five FMUs with linux64 and win64 binaries, and aarch64-linux in the
## FMI 3.0 editions (FMI 2.0 names no ARM platform), all from the release profile; win64
## cross-compiled with MinGW-w64, aarch64 with Debian's cross gcc. mobman_scenario.json beside
## each set (spec §2's error set and start offset, from the model crate, for the test-bench).
WIN := x86_64-pc-windows-gnu
ARM := aarch64-unknown-linux-gnu
FMU_PKGS := $(foreach id,$(FMU_IDS),-p $(subst _,-,$(id)))
## The cross-built libraries alone (`--no-default-features`: without the packager their
## `package-<id>` binary needs), one platform (`make fmus-win`, `make fmus-arm`) or both; the
## packaging needs the release build's packagers.
SHIP_LIBS := --release --lib --no-default-features $(FMU_PKGS)
fmus-win: windows-toolchain
	$(CARGO) build $(SHIP_LIBS) --target $(WIN)
fmus-arm: arm-toolchain
	$(CARGO) build $(SHIP_LIBS) --target $(ARM)
## Both cross-builds in one cargo run: cargo runs one build at a time in target/, and one run of
## both targets keeps both cores busy where each alone ends on one crate at a time.
fmus-cross: windows-toolchain arm-toolchain
	$(CARGO) build $(SHIP_LIBS) --target $(WIN) --target $(ARM)
fmus: build fmus-cross
	@for id in $(FMU_IDS); do $(RELEASE)/package-$$id fmu --lib-dir $(RELEASE) \
	  --win-lib-dir target/$(WIN)/release --out dist || exit 1; \
	  $(RELEASE)/package-$$id fmu --fmi 3 --lib-dir $(RELEASE) \
	  --win-lib-dir target/$(WIN)/release --arm-lib-dir target/$(ARM)/release --out dist/fmi3 || exit 1; done
	@$(RELEASE)/mobman-scenario --out dist
	@$(RELEASE)/mobman-scenario --out dist/fmi3

## The Rust target and Debian's MinGW-w64 for the win64 binaries (installed when missing:
## Debian's packages need root; rustup needs the Rust distribution server).
APT_INSTALL = if [ "$$(id -u)" = 0 ]; then apt-get update -qq && DEBIAN_FRONTEND=noninteractive \
  apt-get install -y -qq $(1); else echo "missing: Debian packages $(1) (install them as root)" >&2; exit 1; fi
windows-toolchain:
	@rustup target list --installed | grep -qx $(WIN) || rustup target add $(WIN)
	@command -v x86_64-w64-mingw32-gcc >/dev/null || { $(call APT_INSTALL,gcc-mingw-w64-x86-64); }

## The Rust target, Debian's cross gcc (the linker and ARM's C runtime) and qemu-user (the ARM
## tests run under it) for the aarch64-linux binaries.
arm-toolchain:
	@rustup target list --installed | grep -qx $(ARM) || rustup target add $(ARM)
	@command -v aarch64-linux-gnu-gcc >/dev/null && command -v qemu-aarch64 >/dev/null || \
	  { $(call APT_INSTALL,gcc-aarch64-linux-gnu libc6-dev-arm64-cross qemu-user); }

## The ARM test importer (fmu-platform, run under qemu) and the guard probe's library, for
## tests/test_arm.py.
arm-tools: arm-toolchain $(AFTER_FMUS)
	$(CARGO) build --release --target $(ARM) -p mobman-testkit --bin fmu-platform -p mobman-guard-probe --lib

## fmi-sim (crates.io, the rust-fmi project's FMI 2.0 and 3.0 simulator) for
## tests/test_importers.py, in target/tools; bindgen makes its FMI bindings and needs Debian's
## libclang-dev. A debug build without debug info: it only drives the FMUs, and builds in a
## third of a release build's time. Its zip reader links Debian's libzstd (libzstd-dev) instead
## of compiling zstd's C sources (40 s of CPU time).
FMI_SIM_VERSION := 0.7.0
importer-tools: $(AFTER_FMUS)
	@target/tools/bin/fmi-sim --version 2>&1 | grep -q "fmi-sim $(FMI_SIM_VERSION)$$" || { \
	  dpkg -s libclang-dev libzstd-dev pkg-config >/dev/null 2>&1 || { $(call APT_INSTALL,libclang-dev libzstd-dev pkg-config); }; \
	  ZSTD_SYS_USE_PKG_CONFIG=1 CARGO_PROFILE_DEV_DEBUG=0 $(CARGO) install fmi-sim \
	    --version $(FMI_SIM_VERSION) --locked --debug --root target/tools; }

## The Windows test importer (fmu-platform.exe), the guard probe's DLL and the stand-in
## bcryptprimitives.dll that Wine 8.0 lacks, for tests/test_windows.py.
wine-tools: windows-toolchain $(AFTER_ARM)
	@command -v wine64 >/dev/null || test -x /usr/lib/wine/wine64 || { $(call APT_INSTALL,wine64); }
	$(CARGO) build --release --target $(WIN) -p mobman-testkit --bin fmu-platform -p mobman-guard-probe --lib
	@mkdir -p target/wine
	x86_64-w64-mingw32-gcc -shared -O2 -o target/wine/bcryptprimitives.dll \
	  fmu/testkit/wine/bcryptprimitives.c -ladvapi32

## dist/mobman_closed_loop.ssp and dist/fmi3/mobman_closed_loop.ssp: the closed loop as an SSP
## 1.0 package of each edition's FMUs (schema-checked); mobman_car_closed_loop.ssp beside each,
## the car-like platform's loop (spec §8).
ssp: fmus venv
	$(VENV)/bin/mobman ssp --out dist/mobman_closed_loop.ssp
	$(VENV)/bin/mobman ssp --fmi 3 --out dist/fmi3/mobman_closed_loop.ssp
	$(VENV)/bin/mobman ssp --platform car --out dist/mobman_car_closed_loop.ssp
	$(VENV)/bin/mobman ssp --platform car --fmi 3 --out dist/fmi3/mobman_car_closed_loop.ssp

## Regenerate the checked-in modelDescription/*.xml (FMI 2.0) and modelDescription/fmi3/*.xml
## (FMI 3.0) from the variable tables (then commit them).
model-descriptions: build
	@for id in $(FMU_IDS); do $(RELEASE)/package-$$id xml --out modelDescription || exit 1; \
	  $(RELEASE)/package-$$id xml --fmi 3 --out modelDescription/fmi3 || exit 1; done
	$(CARGO) test --release -q -p mobman-guard-probe -- --ignored write_model_description

## dist/mobman_testbench-*.whl: the test-bench with the FMUs of both editions, the SSPs and
## mobman_scenario.json as package data, so that `pip install` of it works anywhere the FMUs
## run; built from a copy of testbench/. One wheel per platform, tagged for it: Linux x86-64
## (manylinux, the glibc the shipped libraries need) with the compiled executor, and Windows
## x86-64 without it (the Python loop runs there: the executor is not tested on Windows), nor the
## identification's library (`mobman identify` says so there).
GLIBC_NEEDED = $(shell objdump -T $(RELEASE)/libmobman_*.so | grep -o 'GLIBC_2\.[0-9]*' | sort -uV | tail -1 | sed 's/GLIBC_2\./2_/')
WHEEL_SRC := target/wheel/testbench
wheel: ssp venv
	rm -rf target/wheel && mkdir -p target/wheel && cp -r testbench target/wheel/
	rm -rf $(WHEEL_SRC)/*.egg-info $(WHEEL_SRC)/build dist/mobman_testbench-*.whl
	mkdir -p $(WHEEL_SRC)/mobman/fmus/fmi3
	cp dist/*.fmu dist/mobman_scenario.json dist/*.ssp $(WHEEL_SRC)/mobman/fmus/
	cp dist/fmi3/*.fmu dist/fmi3/mobman_scenario.json dist/fmi3/*.ssp $(WHEEL_SRC)/mobman/fmus/fmi3/
	touch $(WHEEL_SRC)/mobman/fmus/__init__.py $(WHEEL_SRC)/mobman/fmus/fmi3/__init__.py
	$(VPY) -m pip wheel -q --no-deps -w dist -C--build-option=--plat-name=win_amd64 $(WHEEL_SRC)
	rm -rf $(WHEEL_SRC)/build && mkdir -p $(WHEEL_SRC)/mobman/lib && touch $(WHEEL_SRC)/mobman/lib/__init__.py
	cp $(RELEASE)/libmobman_executor.so $(RELEASE)/libmobman_identify.so $(WHEEL_SRC)/mobman/lib/
	$(VPY) -m pip wheel -q --no-deps -w dist \
	  -C--build-option=--plat-name=manylinux_$(GLIBC_NEEDED)_x86_64 $(WHEEL_SRC)

## Regenerate the drawing of the frames and angles and the icon every .fmu carries
## (fmu/common/assets/frames.svg, model.png; then commit them).
drawings: venv
	$(VENV)/bin/python -m mobman.present.drawing --out fmu/common/assets

## Regenerate the identification's noise figure of the docs (docs/_static/identification_noise.png
## and its table, then commit them): the closed loop with estimates identified from logs with
## sensor noise of growing size.
identification-figure: demo-fmus venv
	$(VENV)/bin/python -m mobman.studies.identification --out docs/_static

## Regenerate the reference files every .fmu carries (then commit them): the default
## experiments' results fmu/<crate>/<id>_ref.csv, computed independently of the Rust code by
## mobman.scenario.reference, and the FMI-LS-REF experiments' inputs and results
## fmu/<crate>/references/, from runs of draft .fmu files (the experiments without results)
## through the code `mobman verify` uses (mobman.evidence.references).
references: build venv
	$(VENV)/bin/python -m mobman.scenario.reference --xml modelDescription --out fmu
	@for id in $(FMU_IDS); do $(RELEASE)/package-$$id fmu --draft --lib-dir $(RELEASE) \
	  --out target/references || exit 1; done
	@$(RELEASE)/mobman-scenario --out target/references
	$(VENV)/bin/python -m mobman.evidence.references --fmus target/references --out fmu

## The Python environment: the test-bench (editable) with its test tools.
venv: $(VENV)/.installed
$(VENV)/.installed: testbench/pyproject.toml
	$(PYTHON) -m venv $(VENV)
	$(VPY) -m pip install -q --upgrade pip
	$(VPY) -m pip install -q -e "testbench[test,docs]"
	touch $@

## Everything CI runs: formatting, lints, Rust tests, FMU checks from Python, valgrind. Five
## jobs at a time (pytest-core, fmi-sim's build, the qemu run, Sphinx and cargo's chain each
## hold one: with three, the qemu run once held the Windows tools back 3.5 min), in this order
## (cargo runs one build at a time in target/, ORDERED=1 holds the rest back): the release
## build first, the Python environment beside it; then both cross-builds, and as soon as every
## .fmu is packed the tests that need nothing else (pytest-core) beside the remaining builds:
## fmi-sim's (outside target/), the ARM tools first (their qemu run is the longest test), then
## Sphinx beside the Windows tools, clippy and `cargo doc` (what pytest-platform needs), the
## Rust tests last.
test:
	$(MAKE) -j5 ORDERED=1 importer-tools pytest-core pytest-arm cargo-test pytest-platform lint valgrind


## What a contributor runs before every commit, on a tree built once: formatting, lints, the
## Rust tests and the tests not marked slow.
check:
	$(MAKE) -j2 lint cargo-test pytest-quick

lint: lint-rust lint-python

## Every feature: the benchmarks (`bench`) are linted too.
lint-rust: $(AFTER_WINE)
	$(CARGO) fmt --all -- --check
	$(CARGO) clippy --workspace --all-targets --all-features --release -- -D warnings

## ruff, and the test-bench's layers (import-linter's contracts in testbench/pyproject.toml).
lint-python: venv
	$(VENV)/bin/ruff check tests testbench docs examples
	$(VENV)/bin/ruff format --check tests testbench docs examples
	cd testbench && ../$(VENV)/bin/lint-imports --no-cache
	$(VPY) docs/_ext/docstrings.py

## The documentation site: Sphinx from docs/ (the reference generated from the code), warnings as
## errors, offline, into site/; the Rust crates' pages (cargo doc) beside it in site/rust/. In
## the release profile: rustdoc then reads the dependencies' metadata that clippy's release run
## made, instead of checking them all once more (a third of the CPU time). Sphinx alone is
## `docs-site`: in `make test` it runs beside the builds once the ARM tools are built, instead
## of after `cargo doc` at the end of cargo's chain (where pytest-platform waited 90 s for it).
docs: docs-site docs-rust
	rm -rf site/rust && cp -r target/doc site/rust
docs-site: venv $(AFTER_ARM)
	$(VPY) -m sphinx -E -b html -W --keep-going -q docs site
docs-rust: $(AFTER_LINT)
	RUSTDOCFLAGS="-D warnings" $(CARGO) doc --release --no-deps --workspace -q

# The C-ABI tests load the cdylibs, which `cargo test` alone does not rebuild.
cargo-test: build $(AFTER_DOCS)
	$(CARGO) test --workspace --release

## pytest on two workers (pytest-xdist; a module's tests on one worker, which keeps its
## fixtures), in three parts by what they need built: the FMUs and SSPs alone (pytest-core),
## the ARM test tools (pytest-arm: qemu, one process), and the Windows tools, fmi-sim, the
## wheel and the site (pytest-platform). Each lists its slowest tests, where the time goes; the
## longest modules start first (tests/conftest.py, LONGEST), so that both workers end together.
PYTEST := cd tests && ../$(VPY) -m pytest -q -n 2 --dist loadscope --no-loadscope-reorder
PLATFORM_TESTS := test_windows.py test_importers.py test_wheel.py test_site.py test_compat.py
pytest: pytest-core pytest-arm pytest-platform
pytest-core: ssp
	$(PYTEST) --durations=15 $(addprefix --ignore=,$(PLATFORM_TESTS) test_arm.py) .
pytest-arm: ssp arm-tools
	cd tests && ../$(VPY) -m pytest -q --durations=3 test_arm.py
pytest-platform: ssp wine-tools importer-tools wheel docs
	$(PYTEST) --durations=10 $(PLATFORM_TESTS)

pytest-quick: ssp
	$(PYTEST) -m "not slow" .

## The quick part of the checks: Rust tests and pytest without the tests marked slow.
test-quick: cargo-test pytest-quick

## An instantiate / 1000 steps / terminate / free cycle of each FMU under memcheck.
valgrind: build
	@for id in $(FMU_IDS); do \
	  valgrind -q --leak-check=full --show-leak-kinds=definite,indirect \
	    --errors-for-leak-kinds=definite,indirect --error-exitcode=1 $(RELEASE)/fmu-cycle $$id || exit 1; \
	done

## The FMI call-sequence fuzzers at length: FUZZ_CASES random sequences per FMU, edition and
## interface (FMI 2.0 Co-Simulation and Model Exchange, FMI 3.0 both; `make test` runs 3000 of
## the first, 1000 of the others); prints what the sequences reached.
FUZZ_CASES ?= 100000
fuzz: build
	MOBMAN_FUZZ_CASES=$(FUZZ_CASES) $(CARGO) test --release -p mobman-plant -p mobman-controller \
	  -p mobman-trajectory -p mobman-car-plant -p mobman-car-controller --test abi -- --nocapture \
	  random_

## docs/compatibility.md from real runs: the importer tests of the suite (fmpy, fmi-sim,
## fmutool, Wine, qemu, the SSP engines) with a JUnit report, turned into the page by
## tests/compat.py (then commit it; tests/test_compat.py checks it).
compat: ssp wine-tools arm-tools importer-tools
	cd tests && ../$(VPY) compat.py ../docs/compatibility.md

## Benchmarks (figures only, no assertions): criterion for the model crate, the co-simulation.
bench: fmus venv
	$(CARGO) bench -p mobman-model --features bench
	$(VENV)/bin/mobman bench

clean:
	$(CARGO) clean
	rm -rf dist out $(VENV)
