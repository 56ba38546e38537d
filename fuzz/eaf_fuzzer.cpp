// ELAN files read against a database: any bytes are read into units or refused with the file
// and line; nothing is written (readEaf only reads).
#include "fuzz/fuzz_database.h"
#include "motiondb/elan.h"

using namespace avatara;

extern "C" int AVATARA_FUZZ_ENTRY(const std::uint8_t* data, std::size_t size) {
  static motiondb::Database db = std::move(motiondb::Database::open(fuzz::smallDatabase())).value();
  const std::filesystem::path file = fuzz::writeInput(fuzz::bytesOf(data, size), "fuzz.eaf");
  fuzz::note(motiondb::readEaf(db, file, 1));
  (void)motiondb::readEaf(db, file, std::nullopt);
  return 0;
}
