// The output-folder contract (compare.h): complete before it appears, and never a deletion
// of anything stripcheck did not write itself.
#include "compare/compare.h"

#include <algorithm>
#include <chrono>
#include <cstdlib>
#include <ctime>
#include <fstream>
#include <random>
#include <set>
#include <sstream>

namespace stripcheck::compare
{
  namespace fs = std::filesystem;

  namespace
  {
    /// Absolute, with `.`/`..` and symbolic links resolved as far as the path exists, and
    /// no trailing separator.
    fs::path normal_form(const fs::path &p)
    {
      std::error_code ec;
      fs::path        n = fs::weakly_canonical(fs::absolute(p), ec);
      if (ec)
        n = fs::absolute(p).lexically_normal();
      while (!n.has_filename() && n.has_parent_path() && n != n.root_path())
        n = n.parent_path();
      return n;
    }

    /// true when `a` is `b` or one of its ancestors (component-wise).
    bool is_same_or_ancestor(const fs::path &a, const fs::path &b)
    {
      auto bi = b.begin();
      for (auto ai = a.begin(); ai != a.end(); ++ai, ++bi)
        if (bi == b.end() || *ai != *bi)
          return false;
      return true;
    }

    std::string quoted(const fs::path &p) { return "'" + p.string() + "'"; }

    std::string refusal(const fs::path &given, const std::string &rule)
    {
      return "output folder " + quoted(given) + ": " + rule + "; nothing was written or removed";
    }

    /// The entries a marker lists (empty when the marker lists none or cannot be read).
    std::set<std::string> listed_entries(const fs::path &folder)
    {
      std::set<std::string> names;
      std::ifstream         f(folder / output_marker);
      std::string           line;
      bool                  in_list = false;
      while (std::getline(f, line))
        {
          if (line == "entries:")
            in_list = true;
          else if (in_list && line.rfind("  ", 0) == 0 && line.size() > 2)
            {
              // One plain name per line: never a path that leaves the folder.
              const std::string n = line.substr(2);
              if (n != "." && n != ".." && n.find('/') == std::string::npos && n != output_marker)
                names.insert(n);
            }
        }
      return names;
    }

    std::string now_utc()
    {
      const std::time_t t = std::time(nullptr);
      char              buf[64];
      std::strftime(buf, sizeof buf, "%Y-%m-%dT%H:%M:%SZ", std::gmtime(&t));
      return buf;
    }

    std::string marker_text(const std::string &command, const std::vector<std::string> &entries)
    {
      std::ostringstream s;
      s << "# This folder was made by stripcheck. A later stripcheck run replaces only the entries\n"
        << "# listed below; anything else here is left alone.\n"
        << "command: " << command << "\n"
        << "written: " << now_utc() << "\n"
        << "entries:\n";
      for (const auto &e : entries)
        s << "  " << e << "\n";
      return s.str();
    }

    void write_text(const fs::path &p, const std::string &text)
    {
      std::ofstream f(p);
      f << text;
      f.close();
      if (!f)
        throw OutputFailed("cannot write " + quoted(p));
    }

    std::string random_tag()
    {
      std::random_device rd;
      std::ostringstream s;
      s << std::hex << rd() << rd();
      return s.str();
    }
  } // namespace

  void check_output_target(const fs::path &given)
  {
    if (given.empty())
      throw OutputRefused("output folder '': an empty path; nothing was written or removed");
    const fs::path target = normal_form(given);
    if (target == target.root_path())
      throw OutputRefused(refusal(given, "the root folder is never an output folder"));
    if (const char *home = std::getenv("HOME"); home != nullptr && *home != '\0' && normal_form(home) == target)
      throw OutputRefused(refusal(given, "the home folder is never an output folder"));
    std::error_code ec;
    const fs::path  cwd = normal_form(fs::current_path(ec));
    if (!ec && is_same_or_ancestor(target, cwd))
      throw OutputRefused(refusal(given, "the working folder and its ancestors are never output folders"));

    // Every existing ancestor must be a folder.
    for (fs::path p = target.parent_path(); !p.empty(); p = p.parent_path())
      {
        const fs::file_status st = fs::status(p, ec);
        if (!ec && fs::exists(st))
          {
            if (!fs::is_directory(st))
              throw OutputRefused(refusal(given, quoted(p) + " is a file, so no folder can be made below it"));
            break;
          }
        if (p == p.root_path())
          break;
      }

    const fs::file_status st = fs::status(target, ec);
    if (ec || !fs::exists(st))
      return; // a new folder
    if (!fs::is_directory(st))
      throw OutputRefused(refusal(given, "it exists and is a file, not a folder stripcheck made (stripcheck "
                                         "never overwrites a file it did not write)"));
    if (!fs::is_regular_file(target / output_marker))
      throw OutputRefused(refusal(given, std::string("it exists and was not made by stripcheck (it has no ") +
                                           output_marker +
                                           " marker); stripcheck only replaces folders it made: name a new "
                                           "folder, or remove this one yourself"));
  }

  OutputFolder::OutputFolder(fs::path final_path, std::string command)
    : final_(std::move(final_path))
    , command_(std::move(command))
  {
    check_output_target(final_);
    final_ = normal_form(final_);
    const fs::path parent = final_.parent_path();

    // Make the missing ancestors, each with an empty marker: stripcheck made them.
    std::vector<fs::path> missing;
    for (fs::path p = parent; !fs::exists(p); p = p.parent_path())
      {
        missing.push_back(p);
        if (p == p.root_path())
          break;
      }
    std::error_code ec;
    for (auto it = missing.rbegin(); it != missing.rend(); ++it)
      {
        fs::create_directory(*it, ec);
        if (ec)
          throw OutputRefused(refusal(final_, "cannot make the folder " + quoted(*it) + " (" + ec.message() + ")"));
        write_text(*it / output_marker, marker_text(command_, {}));
      }
    tmp_ = parent / ("." + final_.filename().string() + ".partial-" + random_tag());
    fs::create_directory(tmp_, ec);
    if (ec)
      throw OutputRefused(refusal(final_, "cannot make a folder in " + quoted(parent) + " (" + ec.message() + ")"));
  }

  OutputFolder::~OutputFolder()
  {
    if (!committed_ && !tmp_.empty())
      {
        std::error_code ec;
        fs::remove_all(tmp_, ec); // our own hidden sibling only
      }
  }

  void OutputFolder::write(const std::string &name, const std::string &content) const
  {
    const fs::path p = tmp_ / name;
    if (p.has_parent_path() && p.parent_path() != tmp_)
      {
        std::error_code ec;
        fs::create_directories(p.parent_path(), ec); // inside our own partial folder only
        if (ec)
          throw OutputFailed("cannot make " + quoted(p.parent_path()) + " (" + ec.message() + ")");
      }
    write_text(p, content);
  }

  void OutputFolder::commit()
  {
    check_output_target(final_); // the world may have changed during the solve

    std::vector<std::string> entries;
    for (const auto &e : fs::directory_iterator(tmp_))
      if (e.path().filename() != output_marker)
        entries.push_back(e.path().filename().string());
    std::sort(entries.begin(), entries.end());
    write_text(tmp_ / output_marker, marker_text(command_, entries));

    std::error_code ec;
    if (!fs::exists(final_))
      {
        fs::rename(tmp_, final_, ec);
        if (ec)
          throw OutputFailed("cannot move the finished output into " + quoted(final_) + " (" + ec.message() + ")");
        committed_ = true;
        return;
      }

    // A folder stripcheck made: which of its entries did stripcheck write?
    const std::set<std::string> ours = listed_entries(final_);
    std::vector<std::string>    foreign;
    for (const auto &e : fs::directory_iterator(final_))
      {
        const std::string n = e.path().filename().string();
        if (n != output_marker && ours.count(n) == 0)
          foreign.push_back(n);
      }
    for (const auto &n : entries)
      if (std::find(foreign.begin(), foreign.end(), n) != foreign.end())
        throw OutputRefused(refusal(final_, quoted(final_ / n) +
                                              " exists and was not written by stripcheck; it would be replaced"));

    const fs::path aside = final_.parent_path() / ("." + final_.filename().string() + ".old-" + random_tag());
    if (foreign.empty())
      {
        // Only what stripcheck wrote: swap the whole folder (old aside, new in, old gone).
        fs::rename(final_, aside, ec);
        if (ec)
          throw OutputFailed("cannot move the old output " + quoted(final_) + " aside (" + ec.message() + ")");
        fs::rename(tmp_, final_, ec);
        if (ec)
          {
            std::error_code ec2;
            fs::rename(aside, final_, ec2);
            throw OutputFailed("cannot move the finished output into " + quoted(final_) + " (" + ec.message() + ")");
          }
        committed_ = true;
        fs::remove_all(aside, ec);
        return;
      }

    // Entries stripcheck did not write live here: swap entry by entry, leaving them alone.
    fs::create_directory(aside, ec);
    if (ec)
      throw OutputFailed("cannot make " + quoted(aside) + " (" + ec.message() + ")");
    std::vector<std::string> moved_aside, moved_in;
    auto roll_back = [&]() {
      std::error_code e2;
      for (const auto &n : moved_in)
        fs::rename(final_ / n, tmp_ / n, e2);
      for (const auto &n : moved_aside)
        fs::rename(aside / n, final_ / n, e2);
      fs::remove(aside, e2);
    };
    for (const auto &n : ours)
      if (fs::exists(fs::symlink_status(final_ / n)))
        {
          fs::rename(final_ / n, aside / n, ec);
          if (ec)
            {
              roll_back();
              throw OutputFailed("cannot move the old " + quoted(final_ / n) + " aside (" + ec.message() + ")");
            }
          moved_aside.push_back(n);
        }
    for (const auto &n : entries)
      {
        fs::rename(tmp_ / n, final_ / n, ec);
        if (ec)
          {
            roll_back();
            throw OutputFailed("cannot move " + quoted(final_ / n) + " into place (" + ec.message() + ")");
          }
        moved_in.push_back(n);
      }
    fs::rename(tmp_ / output_marker, final_ / output_marker, ec); // atomic replacement of the old marker
    if (ec)
      {
        roll_back();
        throw OutputFailed("cannot update " + quoted(final_ / output_marker) + " (" + ec.message() + ")");
      }
    committed_ = true;
    fs::remove_all(aside, ec);
    fs::remove(tmp_, ec);
  }
} // namespace stripcheck::compare
