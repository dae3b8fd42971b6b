#include "cosim/output_file.h"

#include <unistd.h>

#include <cstdio>
#include <stdexcept>

namespace aerocosim {

void closeOrThrow(std::ofstream& out, const std::string& path) {
  out.close();
  if (!out) throw std::runtime_error("cannot write " + path + " (disk full?)");
}

OutputFile::OutputFile(std::string path)
    : path_(std::move(path)), temporary_(path_ + ".partial-" + std::to_string(getpid())) {
  out_.open(temporary_, std::ios::binary);
  if (!out_) throw std::runtime_error("cannot write " + path_ + " (does its directory exist and may it be written?)");
}

OutputFile::~OutputFile() {
  if (committed_) return;
  out_.close();
  std::remove(temporary_.c_str());
}

void OutputFile::commit() {
  out_.close();
  if (!out_) throw std::runtime_error("cannot write " + path_ + " (disk full?)");
  if (std::rename(temporary_.c_str(), path_.c_str()) != 0) throw std::runtime_error("cannot create " + path_);
  committed_ = true;
}

}  // namespace aerocosim
