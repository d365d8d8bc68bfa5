// rcll-protogen TABLE.yaml OUT_DIR NAME...: writes OUT_DIR/NAME.proto for each file of the table
// (protogen.h); the NAMEs (the build's list of outputs) must be exactly the table's files.
#include <cstdio>
#include <exception>
#include <fstream>
#include <set>
#include <string>

#include "domain/error.h"
#include "domain/bounded_file.h"
#include "gateway/protogen/protogen.h"

int main(int argc, char** argv) {
  const bool help = argc == 2 && (std::string(argv[1]) == "--help" || std::string(argv[1]) == "-h");
  if (argc < 3) {
    std::fprintf(help ? stdout : stderr,
                 "usage: rcll-protogen TABLE.yaml OUT_DIR NAME...\n"
                 "writes OUT_DIR/NAME.proto for each file of the message table (gateway/msgs/llsf_msgs.yaml);\n"
                 "the NAMEs must be exactly the table's files. Exit 0 written, 1 a bad table, 2 bad arguments.\n");
    return help ? 0 : 2;
  }
  try {
    const std::string table = argv[1];
    const auto files = rcll::gateway::protogen::generate(rcll::domain::read_bounded_file(table, "message table"), table);
    std::set<std::string> want(argv + 3, argv + argc), have;
    for (const auto& f : files) have.insert(f.name);
    if (want != have) {
      std::string only_table, only_build;
      for (const auto& n : have) only_table += want.count(n) ? "" : " " + n;
      for (const auto& n : want) only_build += have.count(n) ? "" : " " + n;
      std::fprintf(stderr, "rcll-protogen: %s: the files of the table and the build's list differ (only in the table:%s; only in the build:%s)\n",
                   table.c_str(), only_table.empty() ? " none" : only_table.c_str(), only_build.empty() ? " none" : only_build.c_str());
      return 1;
    }
    for (const auto& f : files) {
      const std::string path = std::string(argv[2]) + "/" + f.name + ".proto";
      std::ofstream out(path, std::ios::binary);
      out << f.text;
      if (!out.flush()) {
        std::fprintf(stderr, "rcll-protogen: %s: cannot write\n", path.c_str());
        return 1;
      }
    }
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rcll-protogen: %s\n", e.what());
    return 1;
  }
}
