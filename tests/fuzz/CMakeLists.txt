# libFuzzer target for the ZCM and ZSM readers (-DMIMICFACE_FUZZ=ON with clang; see README.md).
if(NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  message(WARNING "MIMICFACE_FUZZ needs clang (-DCMAKE_CXX_COMPILER=clang++): fuzz_zcm_zsm is not built")
  return()
endif()
# The readers' sources are compiled into the target so that libFuzzer's coverage sees them.
set(core ${PROJECT_SOURCE_DIR}/core)
add_executable(fuzz_zcm_zsm fuzz_zcm_zsm.cpp
  ${core}/util/atomic_file.cpp ${core}/util/text_reader.cpp ${core}/io/model_text.cpp ${core}/io/zcm.cpp
  ${core}/io/zsm.cpp
  ${core}/model/face_model.cpp ${core}/model/feature_ids.cpp)
target_include_directories(fuzz_zcm_zsm PRIVATE ${PROJECT_SOURCE_DIR})
target_link_libraries(fuzz_zcm_zsm PRIVATE glm::glm)
target_compile_options(fuzz_zcm_zsm PRIVATE -g -fsanitize=fuzzer,address,undefined)
target_link_options(fuzz_zcm_zsm PRIVATE -fsanitize=fuzzer,address,undefined)
