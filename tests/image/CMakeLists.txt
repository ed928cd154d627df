unfurl_test(png_test png_test.cpp unfurl_image)
# the colour types and bit depths are written with libpng itself
target_link_libraries(png_test PRIVATE PNG::PNG)
unfurl_test(diff_test diff_test.cpp unfurl_image)
