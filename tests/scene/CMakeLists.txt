# Tests of src/scene/.
unfurl_test(scene_parser_test scene_parser_test.cpp unfurl_scene)
unfurl_test(scene_parser_part_test scene_parser_part_test.cpp unfurl_scene)
unfurl_test(scene_parser_view_path_test scene_parser_view_path_test.cpp unfurl_scene)
