#include "upwash/service/journal.hpp"

#include <cerrno>
#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <fstream>

namespace upwash::service {
namespace {

/// A journal starts with this and its record size, so that a journal of another build is refused.
constexpr char kMagic[8] = {'u', 'p', 'w', 'j', 'r', 'n', 'l', '1'};
constexpr std::size_t kHeaderBytes = sizeof kMagic + sizeof(std::uint64_t);

std::string file_name(std::string name) {
  for (char& c : name)
    if (c == '/') c = '_';
  return name + ".journal";
}

void write_all(int fd, const void* data, std::size_t bytes, const std::filesystem::path& path) {
  const char* p = static_cast<const char*>(data);
  while (bytes > 0) {
    const ssize_t n = ::write(fd, p, bytes);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) throw std::runtime_error(path.string() + ": cannot write the journal: " + std::strerror(errno));
    p += n;
    bytes -= static_cast<std::size_t>(n);
  }
}

}  // namespace

Journal::Journal(const ServiceContext& context, const std::string& name, std::size_t record_bytes)
    : record_bytes_(record_bytes) {
  if (context.state_dir.empty()) {
    if (context.resume) throw UsageError("--resume needs --state-dir (the journal to resume from)");
    return;
  }
  path_ = context.state_dir / file_name(name);
  const std::uint64_t size = record_bytes;
  if (context.resume) {
    std::ifstream in(path_, std::ios::binary);
    if (!in) throw ResumeError(path_.string() + ": no journal to resume from");
    std::vector<char> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    std::uint64_t stored = 0;
    if (bytes.size() >= kHeaderBytes) std::memcpy(&stored, bytes.data() + sizeof kMagic, sizeof stored);
    if (bytes.size() < kHeaderBytes || std::memcmp(bytes.data(), kMagic, sizeof kMagic) != 0 || stored != size)
      throw ResumeError(path_.string() + ": not a journal of this program (another build?); cannot resume");
    const std::size_t whole = (bytes.size() - kHeaderBytes) / record_bytes * record_bytes;
    replay_.resize(whole);
    std::memcpy(replay_.data(), bytes.data() + kHeaderBytes, whole);
    fd_ = ::open(path_.c_str(), O_WRONLY | O_CLOEXEC);
    if (fd_ < 0 || ::ftruncate(fd_, static_cast<off_t>(kHeaderBytes + whole)) != 0 ||
        ::lseek(fd_, 0, SEEK_END) < 0)
      throw ResumeError(path_.string() + ": cannot reopen the journal: " + std::strerror(errno));
    return;
  }
  std::filesystem::create_directories(context.state_dir);
  fd_ = ::open(path_.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd_ < 0) throw std::runtime_error(path_.string() + ": cannot create the journal: " + std::strerror(errno));
  char header[kHeaderBytes];
  std::memcpy(header, kMagic, sizeof kMagic);
  std::memcpy(header + sizeof kMagic, &size, sizeof size);
  write_all(fd_, header, sizeof header, path_);
}

Journal::~Journal() {
  if (fd_ >= 0) ::close(fd_);
}

void Journal::append(const void* record) {
  if (fd_ >= 0) write_all(fd_, record, record_bytes_, path_);
}

}  // namespace upwash::service
