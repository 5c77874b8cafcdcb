# ASan + UBSan for the whole build (tests included). UBSan findings abort, so they fail tests.
add_library(bi_sanitize INTERFACE)
if(BI_SANITIZE)
  set(_bi_san_flags -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer)
  target_compile_options(bi_sanitize INTERFACE ${_bi_san_flags})
  target_link_options(bi_sanitize INTERFACE ${_bi_san_flags})
endif()
