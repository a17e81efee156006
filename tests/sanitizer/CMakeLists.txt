# ASan builds only: the leak check at exit survives a dynamic TLS block at page offset 16
# (cmake/asan_default_options.cpp). Without the runtime's default intercept_tls_get_addr=0 it
# dies there ("Tracer caught signal 11") every time.
add_library(sanitizer_dtls_module MODULE dtls_module.cpp)
add_executable(sanitizer_dtls_check dtls_check.cpp)
target_link_libraries(sanitizer_dtls_check PRIVATE ${CMAKE_DL_LIBS} Threads::Threads)
target_compile_options(sanitizer_dtls_module PRIVATE -Wall -Wextra)
target_compile_options(sanitizer_dtls_check PRIVATE -Wall -Wextra)
add_test(NAME Sanitizer.LeakCheckSurvivesDynamicTlsAtPageOffset16
         COMMAND sanitizer_dtls_check $<TARGET_FILE:sanitizer_dtls_module>)
# max_redzone=16 puts the block at page offset 16 (the program checks that it is)
set_tests_properties(Sanitizer.LeakCheckSurvivesDynamicTlsAtPageOffset16 PROPERTIES
                     ENVIRONMENT "ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:max_redzone=16")
