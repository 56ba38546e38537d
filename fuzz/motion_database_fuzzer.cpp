// The motion database as a file someone hands over: mutated SQLite files are opened, checked,
// listed, their clips decoded, their units loaded into a library and spliced. Whatever the
// bytes, each step answers or refuses.
#include "fuzz/fuzz_support.h"
#include "motiondb/database.h"
#include "motiondb/database_unit_library.h"
#include "runtime/motion/splicer.h"

using namespace avatara;

extern "C" int AVATARA_FUZZ_ENTRY(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path file = fuzz::scratch() / "fuzz.db";
  std::error_code ec;
  for (const char* suffix : {"-wal", "-shm", "-journal"}) std::filesystem::remove(file.string() + suffix, ec);
  fuzz::writeInput(fuzz::bytesOf(data, size), "fuzz.db");
  auto db = motiondb::Database::open(file);
  fuzz::note(db);
  if (!db) return 0;
  (void)db->check();
  (void)db->functions();
  if (auto clips = db->clips())
    for (const motiondb::ClipRow& c : *clips) (void)db->clipMotion(c.id);
  auto library = motiondb::DatabaseUnitLibrary::load(*db);
  if (!library) return 0;
  const std::vector<std::string> functions = (*library)->functions();
  std::vector<motion::GestureRequest> requests;
  for (std::size_t i = 0; i < functions.size() && i < 3; ++i) requests.push_back({functions[i], 0.8f, 0.5 + 1.5 * double(i)});
  (void)motion::splice(**library, requests);
  return 0;
}
