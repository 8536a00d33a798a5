# The batch kernel's builds for AVX2 and AVX-512 may define no function that another object could
# share: a weak (inline or template) function built there, picked by the linker for the whole
# program, would run AVX-512 instructions on a CPU without them. Every helper they use must be
# inlined or have internal linkage. Run with -DNM=<nm> -DOBJECTS=<the core library's objects>.
set(checked 0)
foreach(object IN LISTS OBJECTS)
  if(NOT object MATCHES "metrics_lanes_avx")
    continue()
  endif()
  math(EXPR checked "${checked} + 1")
  execute_process(COMMAND ${NM} -C --defined-only ${object} OUTPUT_VARIABLE symbols
                  RESULT_VARIABLE status)
  if(NOT status EQUAL 0)
    message(FATAL_ERROR "${NM} failed on ${object}")
  endif()
  string(REGEX MATCHALL "[^\n]* [WwiT] [^\n]*" exported "${symbols}")
  foreach(line IN LISTS exported)
    if(NOT line MATCHES " T drivesweep::lanes::(physical_)?(scenario_)?kernel_avx(2|512)\\(")
      message(FATAL_ERROR "${object} defines a symbol other objects could use: ${line}")
    endif()
  endforeach()
endforeach()
if(checked EQUAL 0)
  message(FATAL_ERROR "no metrics_lanes_avx* object among: ${OBJECTS}")
endif()
message(STATUS "${checked} kernel objects export only their kernels")
