#pragma once
// The objects the shared facts talk about (workpieces, machines, robots, operations), as
// interned ids: a fact's object argument is a 32-bit id, compared as an integer; its name is
// kept once in a process-wide symbol table (like CLIPS's symbol table, or the object table of
// a Fast Downward task) and is read only at the boundaries (the WmSync wire key, logs, the
// PDDL projection). Ids are handed out in first-seen order and are never written anywhere nor
// used to order anything: containers that iterate keep the names' order (Obj's operator< is
// by name), so interning cannot change what the agents decide.
#include <cstdint>
#include <string>

namespace rcll::agent {

/// An interned object name. Obj{} is the empty name (id 0).
class Obj {
 public:
  Obj() = default;
  /// Interns `name` (thread-safe; the same name always gives the same id in one process).
  explicit Obj(const std::string& name);
  explicit Obj(const char* name) : Obj(std::string(name)) {}
  /// The object's name; the reference stays valid for the life of the process.
  const std::string& name() const;
  uint32_t id() const { return id_; }
  bool empty() const { return id_ == 0; }
  bool operator==(const Obj& o) const { return id_ == o.id_; }
  bool operator!=(const Obj& o) const { return id_ != o.id_; }
  /// By name, so ordered containers keep the order they had with names.
  bool operator<(const Obj& o) const { return id_ != o.id_ && name() < o.name(); }
  /// The id a name has, without interning it; 0 when it was never seen.
  static uint32_t lookup(const std::string& name);
  /// The object of an id handed out before (Fact keeps ids).
  static Obj from_id(uint32_t id) {
    Obj o;
    o.id_ = id;
    return o;
  }
  /// How many names are interned (the empty name included).
  static std::size_t table_size();

 private:
  uint32_t id_ = 0;
};

}  // namespace rcll::agent
