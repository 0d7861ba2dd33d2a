# SPDX-License-Identifier: GPL-3.0-or-later
# meshpress::pipeline: the jobs (load, the core step, save) between the command line and the
# libraries; the diff job writes its picture with stb.
meshpress_layer(pipeline FOLDERS tools/pipeline DEPENDS formats optimize diff geometry model base
  SOURCES
    io.cc
    materials.cc
    pipeline.cc
    publish.cc
    report_json.cc
    resolve.cc)
target_link_libraries(meshpress_pipeline PRIVATE $<BUILD_INTERFACE:PkgConfig::STB>)
