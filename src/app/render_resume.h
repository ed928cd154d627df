// A render's output folder: what its manifest records of the inputs that change bytes, what
// --resume checks against it, and the manifest a failed run leaves.
#pragma once

#include <exception>
#include <string>
#include <vector>

#include "output/file_writer.h"
#include "scene/scene_desc.h"

namespace unfurl {

// `{"<file>": "<sha256>", ...}`: every mesh file the scene's parts and reflector read (as resolved
// against the scene's folder), for the manifest's "mesh_sha256". Throws InputError when one cannot
// be read.
std::string MeshFilesField(const SceneDesc& scene);

// The manifest fields --resume requires to be equal: everything that changes a file's bytes.
extern const char* const kResumeKeys[];

// Throws InputError "--resume: <out_dir>: <key> was <old>, now <new>; start without --resume to
// redraw" for the first of kResumeKeys whose value in `earlier` differs from `now` (a mesh file:
// "the mesh file F has changed (sha256 was A, now B)").
void CheckResumeMatches(const Manifest& earlier, const OutputFolder::Fields& now, const std::string& out_dir);

// the files an earlier run's manifest lists that are still on disk as it says (size and hash)
std::vector<OutputFolder::Entry> VerifiedEarlierFiles(const Manifest& manifest, const std::string& root);

// While a command writes a folder: if it leaves by an exception, the destructor writes the
// manifest of what is complete with status `status_on_failure` ("failed"), so that --resume need
// not draw it again; then the error goes on to main(). Declare it before anything that writes
// through `out` from another thread (FramePipeline), so that it runs after that has stopped.
class ManifestOnFailure {
 public:
  ManifestOnFailure(OutputFolder* out, const OutputFolder::Fields* fields, std::string status_on_failure = "failed")
      : out_(out), fields_(fields), status_(std::move(status_on_failure)), exceptions_(std::uncaught_exceptions()) {}
  ~ManifestOnFailure();
  // the command wrote its final manifest: an error after it (a --compare that fails) leaves it
  void Disarm() { out_ = nullptr; }
  ManifestOnFailure(const ManifestOnFailure&) = delete;
  ManifestOnFailure& operator=(const ManifestOnFailure&) = delete;

 private:
  OutputFolder* out_;
  const OutputFolder::Fields* fields_;
  std::string status_;
  int exceptions_;
};

}  // namespace unfurl
