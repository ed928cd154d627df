# Tests of src/scene/.
unfurl_test(scene_parser_test scene_parser_test.cpp unfurl_scene)
