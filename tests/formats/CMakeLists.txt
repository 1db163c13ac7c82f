# SPDX-License-Identifier: MIT
davn_add_test(test_formats DATA
  LIBS davn_pipeline davn_formats ZLIB::ZLIB
  SOURCES h5.cpp trace.cpp road.cpp layout.cpp released.cpp dataset.cpp)

# dataset-v2 through netCDF4 and xarray against h5py (Debian's python3-netcdf4,
# python3-xarray and python3-h5py: /usr/bin/python3, not a python3 on PATH).
add_test(NAME dataset_v2_reads_alike_in_netcdf
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/netcdf_check.py $<TARGET_FILE:davn>
                 ${PROJECT_SOURCE_DIR}/data/fixtures/ring-collision ${CMAKE_CURRENT_BINARY_DIR}/netcdf)
