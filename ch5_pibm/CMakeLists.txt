# ch5_pibm: D3Q15/D2Q9 LBM + particulate IBM + Hertz-Mindlin DEM spheres, thesis chapter 5.
file(GLOB CH5_SOURCES CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/*.cpp)
add_library(pfdem_ch5 STATIC ${CH5_SOURCES})
target_link_libraries(pfdem_ch5 PUBLIC pfdem::common)
target_include_directories(pfdem_ch5 PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
pfdem_set_warnings(pfdem_ch5)

add_executable(ch5_pibm main.cpp)
target_link_libraries(ch5_pibm PRIVATE pfdem_ch5)
target_compile_definitions(ch5_pibm PRIVATE PFDEM_CASES_DIR="${CMAKE_CURRENT_SOURCE_DIR}/cases")
pfdem_set_warnings(ch5_pibm)
