unfurl_test(error_test error_test.cpp unfurl_core)
unfurl_test(suggest_test suggest_test.cpp unfurl_core)
unfurl_test(warning_test warning_test.cpp unfurl_core)
unfurl_test(check_test check_test.cpp unfurl_core)
