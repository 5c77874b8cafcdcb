# ASan + UBSan for the whole build (tests included). UBSan findings abort, so they fail tests.
add_library(bi_sanitize INTERFACE)
if(BI_SANITIZE)
  set(_bi_san_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(bi_sanitize INTERFACE ${_bi_san_flags})
  target_link_options(bi_sanitize INTERFACE ${_bi_san_flags})
  # Lets a test that sweeps many inputs take fewer of them where each costs ten times more.
  target_compile_definitions(bi_sanitize INTERFACE BI_SANITIZED_BUILD)
endif()
