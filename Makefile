# SPDX-License-Identifier: MIT
# Thin front end over CMake and the pipeline. `make help` lists the targets.

config ?= release
BUILD  := build/$(config)
DAVN   := $(BUILD)/davn
JOBS   ?= $(shell nproc 2>/dev/null || echo 2)
PREFIX ?= /usr/local

# Debian 12 packages davn needs to build, test, package (dpkg-dev) and make
# datasets, alone or as a Snakemake workflow on Slurm (workflow/), and its
# Python package (python/: xarray, netCDF4, PyTorch, pybind11, pytest); rdflib
# reads a release's croissant.json in its test.
DEBIAN_PACKAGES := build-essential cmake pkg-config git \
  libeigen3-dev libpugixml-dev libhdf5-dev zlib1g-dev libdeflate-dev libisal-dev libssl-dev \
  libcli11-dev libtomlplusplus-dev nlohmann-json3-dev libfmt-dev libboost-dev catch2 \
  sumo sumo-tools libfaketime \
  python3-h5py python3-numpy python3-matplotlib python3-rdflib \
  python3-dev pybind11-dev python3-xarray python3-netcdf4 python3-pytest python3-torch \
  clang-14 libclang-rt-14-dev time dpkg-dev \
  snakemake slurm-wlm munge

CMAKE_FLAGS_release  := -DCMAKE_BUILD_TYPE=Release
CMAKE_FLAGS_debug    := -DCMAKE_BUILD_TYPE=Debug
CMAKE_FLAGS_sanitize := -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDAVN_SANITIZE=ON
CMAKE_FLAGS_fuzz     := -DCMAKE_BUILD_TYPE=RelWithDebInfo -DDAVN_FUZZ=ON -DDAVN_TESTS=OFF \
                        -DCMAKE_C_COMPILER=clang-14 -DCMAKE_CXX_COMPILER=clang++-14
ifeq ($(origin CMAKE_FLAGS_$(config)),undefined)
  $(error unknown config '$(config)': use release, debug, sanitize or fuzz)
endif

export SUMO_HOME ?= /usr/share/sumo

.PHONY: all deps configure build davn python test dataset dataset-quick bench fuzz install package clean help

all: build

help:
	@echo "make               install missing Debian packages, configure and build ($(BUILD))"
	@echo "make test          build and run every test (config=sanitize for ASan+UBSan)"
	@echo "make python        build the Python package davn in $(BUILD)/python (PYTHONPATH=$(BUILD)/python)"
	@echo "make dataset       build, then run data/configs/default-sweep.toml (the report's sweep)"
	@echo "make dataset-quick a short sweep for a quick look"
	@echo "make bench         run the benchmarks in bench/"
	@echo "make fuzz          run the libFuzzer targets (FUZZ_SECONDS=60 each)"
	@echo "make install       build davn and install it with its data (PREFIX=$(PREFIX))"
	@echo "make package       build, then a Debian package of the same files in $(BUILD)/package"
	@echo "make deps          install the Debian packages that are missing"

deps:
	@missing=""; for p in $(DEBIAN_PACKAGES); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "install ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -z "$$missing" ]; then exit 0; fi; \
	echo "davn: installing missing Debian packages:$$missing"; \
	if [ "$$(id -u)" = 0 ]; then SUDO=""; \
	elif command -v sudo >/dev/null 2>&1; then SUDO="sudo"; \
	else echo "davn: need root or sudo to install:$$missing" >&2; \
	     echo "      run as root: apt-get install$$missing" >&2; exit 1; fi; \
	$$SUDO apt-get update -qq && \
	DEBIAN_FRONTEND=noninteractive $$SUDO apt-get install -y -qq --no-install-recommends $$missing

$(BUILD)/CMakeCache.txt: | deps
	cmake -S . -B $(BUILD) $(CMAKE_FLAGS_$(config))

configure: deps $(BUILD)/CMakeCache.txt

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# Only the davn binary: what the dataset targets need.
davn: configure
	cmake --build $(BUILD) -j $(JOBS) --target davn

# The Python package: davn/ and its native module, for Debian's python3.
python: configure
	cmake --build $(BUILD) -j $(JOBS) --target _davn
	@echo "davn: export PYTHONPATH=$(CURDIR)/$(BUILD)/python"

test: build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS) --timeout 1500

dataset: davn
	$(DAVN) sweep data/configs/default-sweep.toml -j $(JOBS)

dataset-quick: davn
	$(DAVN) sweep data/configs/quick-sweep.toml -j $(JOBS)

bench: build
	bench/run $(BUILD)

install: build
	cmake --install $(BUILD) --prefix $(PREFIX)

# cpack installs the whole project as built (CMAKE_SKIP_INSTALL_ALL_DEPENDENCY),
# so the build is explicit here.
package: build
	cd $(BUILD) && cpack -G DEB
	@ls $(BUILD)/package/*.deb

FUZZ_SECONDS ?= 60
# Only the fuzz targets: the fuzz build instruments the libraries, which
# the other executables are not linked for.
fuzz:
	$(MAKE) config=fuzz configure
	cmake --build build/fuzz -j $(JOBS) --target fuzz_fcd
	fuzz/run build/fuzz $(FUZZ_SECONDS)

clean:
	rm -rf build
