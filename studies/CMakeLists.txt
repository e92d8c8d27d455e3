# crushpad::studies: the study-file schema and runner, the study kinds, and the `crushpad` CLI.
# Study files live at the top of studies/ (studies/*.toml); the code in studies/runner/, by job:
# cli/ (the crushpad command), schema/ (study-file schema, validation, a model's inputs from a
# file), kinds/ (one file or two per study kind), results/ (result directory, summary.json).
file(GLOB STUDIES_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/runner/*/*.cpp)
list(REMOVE_ITEM STUDIES_SOURCES ${CMAKE_CURRENT_SOURCE_DIR}/runner/cli/main.cpp)
# version.cpp: the git describe and build type of this build, rewritten at every build when they change.
set(CRUSHPAD_VERSION_SOURCE ${CMAKE_BINARY_DIR}/generated/version.cpp)
add_custom_target(crushpad_version_source
  COMMAND ${CMAKE_COMMAND} -DSRC=${PROJECT_SOURCE_DIR} -DOUT=${CRUSHPAD_VERSION_SOURCE}
          -DBUILD_TYPE=${CMAKE_BUILD_TYPE} -P ${PROJECT_SOURCE_DIR}/cmake/write_version.cmake
  BYPRODUCTS ${CRUSHPAD_VERSION_SOURCE}
  COMMENT "crushpad version from git describe")
# shipped_studies.cpp: the text of every studies/*.toml, for `crushpad new`.
include(${PROJECT_SOURCE_DIR}/cmake/embed_studies.cmake)
set(CRUSHPAD_SHIPPED_STUDIES_SOURCE ${CMAKE_BINARY_DIR}/generated/shipped_studies.cpp)
crushpad_embed_studies(${CMAKE_CURRENT_SOURCE_DIR} ${CRUSHPAD_SHIPPED_STUDIES_SOURCE})
add_library(crushpad_studies ${STUDIES_SOURCES} ${CRUSHPAD_VERSION_SOURCE} ${CRUSHPAD_SHIPPED_STUDIES_SOURCE})
add_dependencies(crushpad_studies crushpad_version_source)
add_library(crushpad::studies ALIAS crushpad_studies)
target_include_directories(crushpad_studies PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crushpad_studies
  PUBLIC crushpad::core nlohmann_json::nlohmann_json
  PRIVATE PkgConfig::TOMLPP CLI11::CLI11)

# Libraries whose models the study kinds run. An issue that adds a kind (kind_<name>.cpp) adds its
# library here, e.g. fe_head for head_impact, doe for doe.
set(STUDY_MODEL_LIBRARIES fe_head occupant structures doe calibrate optimize)
foreach(lib IN LISTS STUDY_MODEL_LIBRARIES)
  if(TARGET crushpad::${lib})
    target_link_libraries(crushpad_studies PUBLIC crushpad::${lib})
  endif()
endforeach()

# build/crushpad, as scripts/main.sh calls it.
add_executable(crushpad runner/cli/main.cpp)
target_link_libraries(crushpad PRIVATE crushpad::studies)
set_target_properties(crushpad PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
