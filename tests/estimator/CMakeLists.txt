# estimator tests
suitkf_add_test(rotation_model_test SOURCES rotation_model_test.cpp LIBS suitkf::estimator LABELS unit)
suitkf_add_test(scalar_math_test SOURCES scalar_math_test.cpp LIBS suitkf::estimator LABELS unit)
suitkf_add_test(scalar_update_test SOURCES scalar_update_test.cpp LIBS suitkf::estimator LABELS unit)
suitkf_add_test(rotation_filter_test SOURCES rotation_filter_test.cpp LIBS suitkf::estimator LABELS unit)
suitkf_add_test(parent_reference_test SOURCES parent_reference_test.cpp LIBS suitkf::estimator LABELS unit)
suitkf_add_test(body_model_test SOURCES body_model_test.cpp LIBS suitkf::estimator LABELS unit)
suitkf_add_test(joint_constraints_test SOURCES joint_constraints_test.cpp LIBS suitkf::estimator LABELS unit)
suitkf_add_test(output_constraints_test SOURCES output_constraints_test.cpp LIBS suitkf::estimator
                LABELS unit)
suitkf_add_test(estimator_foot_contact_test SOURCES foot_contact_test.cpp LIBS suitkf::estimator LABELS unit)
suitkf_add_test(fixed_point_test SOURCES fixed_point_test.cpp LIBS suitkf::estimator LABELS unit)
suitkf_add_test(gyro_reacquisition_test SOURCES gyro_reacquisition_test.cpp LIBS suitkf::estimator
                LABELS unit)
suitkf_add_test(heading_alignment_test SOURCES heading_alignment_test.cpp LIBS suitkf::estimator
                LABELS unit)
suitkf_add_test(innovation_adaptation_test SOURCES innovation_adaptation_test.cpp
                LIBS suitkf::estimator LABELS unit)
# The filter's paths of a core without SIMD (Cortex-M), on the host: Eigen not vectorising.
suitkf_add_test(estimator_no_simd_test SOURCES no_simd_test.cpp LIBS suitkf::estimator LABELS unit)
target_compile_definitions(estimator_no_simd_test PRIVATE EIGEN_DONT_VECTORIZE)
if(SUITKF_HOST_TOOLS)
  # These run the filter on real recorded data, read through the host-side loaders.
  suitkf_add_test(skeleton_filter_test SOURCES skeleton_filter_test.cpp
                  LIBS suitkf::edit suitkf::metrics LABELS unit)
  suitkf_add_test(allocation_test SOURCES allocation_test.cpp LIBS suitkf::io LABELS unit)
  suitkf_add_test(filter_faults_test SOURCES filter_faults_test.cpp LIBS suitkf::edit LABELS unit)
endif()

# The estimator built freestanding for bare-metal Cortex-M: float on the M4F, fixed point on the
# FPU-less M3. Each builds a separate tree below this one with the cross toolchain; the link
# fails if anything pulls in the heap or exceptions (cmake/no_heap.cmake).
find_program(SUITKF_ARM_GXX arm-none-eabi-g++)
if(SUITKF_ARM_GXX)
  foreach(cfg "cortex-m4f;float" "cortex-m3;fixed")
    list(GET cfg 0 core)
    list(GET cfg 1 scalar)
    set(dir ${CMAKE_BINARY_DIR}/mcu/estimator-${core})
    add_test(NAME estimator_builds_for_${core}_${scalar}
             COMMAND sh -c "cmake -S '${CMAKE_CURRENT_SOURCE_DIR}/mcu' -B '${dir}' --toolchain '${PROJECT_SOURCE_DIR}/cmake/toolchains/${core}.cmake' -DSUITKF_MCU_SCALAR=${scalar} >/dev/null && cmake --build '${dir}' --target estimator_image")
    set_tests_properties(estimator_builds_for_${core}_${scalar} PROPERTIES LABELS "unit;mcu"
                         FIXTURES_SETUP mcu_${core})
  endforeach()
  add_test(NAME estimator_heap_trap_rejects_malloc
           COMMAND cmake --build ${CMAKE_BINARY_DIR}/mcu/estimator-cortex-m4f --target heap_probe)
  set_tests_properties(estimator_heap_trap_rejects_malloc PROPERTIES WILL_FAIL TRUE
                       LABELS "unit;mcu" FIXTURES_REQUIRED mcu_cortex-m4f)
else()
  message(WARNING "arm-none-eabi-g++ not found: the Cortex-M build tests are not registered")
endif()
if(SUITKF_HOST_TOOLS)
  suitkf_add_test(joint_specs_test SOURCES joint_specs_test.cpp LIBS suitkf::bvh suitkf::estimator
                  LABELS unit)
endif()
