# crushpad::fe_head: explicit updated-Lagrangian hex8 solver for a head(form) striking padding.
# Uses only crushpad::core. -O3 on the kernels: they are written to vectorise.
file(GLOB FE_HEAD_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/*.cpp
     ${CMAKE_CURRENT_SOURCE_DIR}/mesh_io/*.cpp)
add_library(crushpad_fe_head ${FE_HEAD_SOURCES})
add_library(crushpad::fe_head ALIAS crushpad_fe_head)
target_include_directories(crushpad_fe_head PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(crushpad_fe_head PUBLIC crushpad::core OpenMP::OpenMP_CXX)
target_compile_options(crushpad_fe_head PRIVATE $<$<CONFIG:Release>:-O3>)
