unfurl_test(png_test png_test.cpp unfurl_image)
unfurl_test(diff_test diff_test.cpp unfurl_image)
