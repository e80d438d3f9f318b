# libFuzzer targets (ARCHCOLLAGE_FUZZ, the fuzz preset; `make fuzz` runs them).
# Each reads one kind of untrusted input the program accepts; any crash,
# sanitizer report, leak or timeout is a finding.
function(archcollage_fuzz_target name)
  add_executable(${name} ${name}.cpp ${ARGN})
  target_link_options(${name} PRIVATE -fsanitize=fuzzer)
  archcollage_warnings(${name})
endfunction()

archcollage_fuzz_target(fuzz_mesh_blob)
target_link_libraries(fuzz_mesh_blob PRIVATE tools)

archcollage_fuzz_target(fuzz_composition)
target_link_libraries(fuzz_composition PRIVATE app_document)

archcollage_fuzz_target(fuzz_cut_spec)
target_link_libraries(fuzz_cut_spec PRIVATE app_library)

# The script reader needs no GUI: its source alone, not the gui room.
archcollage_fuzz_target(fuzz_gui_script ${PROJECT_SOURCE_DIR}/app/gui/gui_script_reader.cpp)
target_include_directories(fuzz_gui_script PRIVATE ${PROJECT_SOURCE_DIR}/app/gui)

archcollage_fuzz_target(fuzz_import)
target_link_libraries(fuzz_import PRIVATE tools)

add_custom_target(fuzz_targets DEPENDS fuzz_mesh_blob fuzz_composition fuzz_cut_spec fuzz_gui_script fuzz_import)
