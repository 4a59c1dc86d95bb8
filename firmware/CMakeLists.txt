# Flight code: header-only templates over the scalar type and the generated dims.
# Fixed sizes, no heap, no exceptions, no RTTI, no iostream.
add_library(rocket_firmware INTERFACE)
target_include_directories(rocket_firmware INTERFACE ${PROJECT_SOURCE_DIR})
target_link_libraries(rocket_firmware INTERFACE Eigen3::Eigen)
target_compile_features(rocket_firmware INTERFACE cxx_std_17)
