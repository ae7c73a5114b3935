# SPDX-License-Identifier: Apache-2.0
seakeep_add_layer(waves DEPENDS seakeep::core PUBLIC_LIBS Boost::headers)
# glibc's vector math library (libmvec, in libc6-dev): the wave sums' cosines, sines and
# exponentials four at a time where the CPU has AVX2 (lib/waves/linear_field.cpp checks at run time).
if(CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
  find_library(SEAKEEP_MVEC_LIBRARY mvec)
  if(SEAKEEP_MVEC_LIBRARY)
    target_link_libraries(seakeep_waves PRIVATE mvec)
    target_compile_definitions(seakeep_waves PRIVATE SEAKEEP_WAVES_MVEC=1)
  endif()
endif()
