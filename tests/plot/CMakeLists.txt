unfurl_test(nice_ticks_test nice_ticks_test.cpp unfurl_plot)
unfurl_test(plot_test plot_test.cpp unfurl_plot unfurl_image)
unfurl_test(overlay_test overlay_test.cpp unfurl_plot)
unfurl_test(overlay_labels_test overlay_labels_test.cpp unfurl_plot)
