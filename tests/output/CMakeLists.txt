unfurl_test(sha256_test sha256_test.cpp unfurl_output)
unfurl_test(file_writer_test file_writer_test.cpp unfurl_output)
unfurl_test(video_test video_test.cpp unfurl_output unfurl_image)
unfurl_test(progress_test progress_test.cpp unfurl_output)
# EncodeVideo refusals of a malformed job
unfurl_test(video_messages_test video_messages_test.cpp unfurl_output)
unfurl_test(special_files_test special_files_test.cpp unfurl_output)
unfurl_test(output_folder_test output_folder_test.cpp unfurl_output)
