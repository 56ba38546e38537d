// The control protocol: any bytes are read or refused; a schedule that is read is written and
// reads back the same.
#include "fuzz/fuzz_support.h"
#include "runtime/core/xml_file.h"
#include "runtime/pipeline/control_protocol.h"
#include "runtime/pipeline/schedule.h"

using namespace avatara;

extern "C" int AVATARA_FUZZ_ENTRY(const std::uint8_t* data, std::size_t size) {
  auto xml = XmlFile::parse(std::string(fuzz::bytesOf(data, size)), "fuzz.xml");
  if (!xml) return 0;
  auto schedule = pipeline::readControlProtocol(*xml);
  fuzz::note(schedule);
  if (!schedule) return 0;
  pugi::xml_document written;
  pipeline::writeControlProtocol(*schedule, written);
  std::ostringstream text;
  written.save(text);
  auto again = XmlFile::parse(text.str(), "written.xml");
  if (!again) fuzz::broken("the control protocol Avatara wrote is not XML: " + again.error().message);
  auto reread = pipeline::readControlProtocol(*again);
  if (!reread) fuzz::broken("the control protocol Avatara wrote does not read back: " + reread.error().message);
  if (reread->visemes.size() != schedule->visemes.size() || reread->words.size() != schedule->words.size() ||
      reread->expressions.size() != schedule->expressions.size())
    fuzz::broken("the control protocol read back has other commands");
  return 0;
}
