#include "vdbmesh/readback/inp_deck.h"

#include "vdbmesh/util/errors.h"

#include "util/text_case.h"

#include <algorithm>
#include <cctype>
#include <charconv>
#include <cstring>
#include <fstream>
#include <sstream>

namespace vdbmesh {

namespace {

// VTK cell types: tetra 10, hexahedron 12, pyramid 14, quadratic tetra 24, quadratic hexahedron 25.
const InpElementType kTypes[] = {
    {"C3D4", 4, 10},
    {"C3D5", 5, 14},
    {"C3D8", 8, 12},
    {"C3D8R", 8, 12},
    {"C3D8I", 8, 12},
    {"C3D10", 10, 24},
    {"C3D20", 20, 25},
    {"C3D20R", 20, 25},
};

using detail::upper;

std::string
trim(const std::string& s)
{
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

std::vector<std::string>
splitCommas(const std::string& line)
{
    std::vector<std::string> out;
    std::string item;
    std::istringstream s(line);
    while (std::getline(s, item, ',')) out.push_back(trim(item));
    if (!line.empty() && line.back() == ',') out.push_back("");
    return out;
}

// "*ELEMENT, TYPE=C3D8, ELSET=HEX" -> keyword "ELEMENT" and upper-case parameters.
struct KeywordLine
{
    std::string keyword;
    std::map<std::string, std::string> params;
};

KeywordLine
parseKeyword(const std::string& line)
{
    KeywordLine k;
    const auto items = splitCommas(line.substr(1));
    k.keyword = upper(items.empty() ? "" : items[0]);
    for (std::size_t i = 1; i < items.size(); ++i) {
        const auto eq = items[i].find('=');
        if (eq == std::string::npos) {
            k.params[upper(items[i])] = "";
        } else {
            k.params[upper(trim(items[i].substr(0, eq)))] = trim(items[i].substr(eq + 1));
        }
    }
    return k;
}

// Set members allowed in all, beyond kMembersPerDefinedId per node and element (reserveMembers).
constexpr std::uint64_t kMemberSlack = 1u << 20;
constexpr std::uint64_t kMembersPerDefinedId = 32;

class Parser
{
public:
    explicit Parser(std::string path) : mPath(std::move(path)) {}

    [[noreturn]] void fail(const std::string& what) const
    {
        throw InputError(mPath + ":" + std::to_string(mLine) + ": " + what);
    }

    std::uint64_t integer(const std::string& s) const
    {
        std::uint64_t v = 0;
        const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
        if (r.ec != std::errc() || r.ptr != s.data() + s.size())
            fail("expected a positive integer, found '" + s + "'");
        return v;
    }

    double number(const std::string& s) const
    {
        double v = 0;
        const char* b = s.data();
        if (!s.empty() && s[0] == '+') ++b;
        const auto r = std::from_chars(b, s.data() + s.size(), v);
        if (r.ec != std::errc() || r.ptr != s.data() + s.size())
            fail("expected a number, found '" + s + "'");
        return v;
    }

    InpDeck run()
    {
        std::ifstream in(mPath);
        if (!in) throw InputError(mPath + ": cannot open the deck");
        std::string line;
        while (std::getline(in, line)) {
            ++mLine;
            if (!line.empty() && line.back() == '\r') line.pop_back();
            if (line.rfind("**", 0) == 0) {
                loadComment(line);
                continue;
            }
            if (trim(line).empty()) continue;
            if (line[0] == '*') {
                finishElementLine();
                mKeyword = parseKeyword(line);
                startKeyword();
                continue;
            }
            dataLine(line);
        }
        finishElementLine();
        if (in.bad()) throw InputError(mPath + ": read error");
        if (mDeck.nodes.empty()) throw InputError(mPath + ": no *NODE data; not an input deck");
        return std::move(mDeck);
    }

private:
    void startKeyword()
    {
        const auto& k = mKeyword.keyword;
        mCurrentSet.clear();
        if (k == "ELEMENT") {
            const auto type = mKeyword.params.find("TYPE");
            if (type == mKeyword.params.end()) fail("*ELEMENT without TYPE");
            const InpElementType* t = findInpElementType(upper(type->second));
            if (!t)
                fail("element type " + type->second +
                    " is not a solid type vdbmesh reads (C3D4, C3D5, C3D8, C3D10, C3D20)");
            mDeck.elements.push_back(InpElementBlock{t, {}, {}});
            mCurrentSet = upper(mKeyword.params.count("ELSET") ? mKeyword.params["ELSET"] : "");
        } else if (k == "NODE") {
            mCurrentSet = upper(mKeyword.params.count("NSET") ? mKeyword.params["NSET"] : "");
        } else if (k == "NSET") {
            mCurrentSet = upper(mKeyword.params["NSET"]);
            if (mCurrentSet.empty()) fail("*NSET without NSET=");
            mDeck.nodeSets[mCurrentSet];
        } else if (k == "ELSET") {
            mCurrentSet = upper(mKeyword.params["ELSET"]);
            if (mCurrentSet.empty()) fail("*ELSET without ELSET=");
            mDeck.elementSets[mCurrentSet];
        }
    }

    void dataLine(const std::string& line)
    {
        const auto& k = mKeyword.keyword;
        if (k == "HEADING") {
            mDeck.heading.push_back(line);
        } else if (k == "NODE") {
            const auto items = splitCommas(line);
            if (items.size() < 4) fail("a node needs an id and three coordinates");
            const std::uint64_t id = integer(items[0]);
            if (!mDeck.nodeIndex.emplace(id, std::uint32_t(mDeck.nodeIds.size())).second)
                fail("node " + items[0] + " is defined twice");
            mDeck.nodeIds.push_back(id);
            for (int a = 1; a <= 3; ++a) mDeck.nodes.push_back(number(items[a]));
            if (!mCurrentSet.empty()) mDeck.nodeSets[mCurrentSet].push_back(id);
        } else if (k == "ELEMENT") {
            for (const auto& item : splitCommas(line)) {
                if (!item.empty()) mPending.push_back(integer(item));
            }
            if (mPending.size() >= std::size_t(mDeck.elements.back().type->nodes) + 1)
                finishElementLine();
        } else if (k == "NSET" || k == "ELSET") {
            setLine(line, k == "NSET" ? mDeck.nodeSets : mDeck.elementSets);
        }
    }

    void setLine(const std::string& line, std::map<std::string, std::vector<std::uint64_t>>& sets)
    {
        auto& members = sets[mCurrentSet];
        const auto items = splitCommas(line);
        if (mKeyword.params.count("GENERATE")) {
            if (items.size() < 2) fail("GENERATE needs first, last[, step]");
            const std::uint64_t first = integer(items[0]), last = integer(items[1]);
            const std::uint64_t step =
                items.size() > 2 && !items[2].empty() ? integer(items[2]) : 1;
            if (step == 0 || last < first) fail("GENERATE needs first <= last and a positive step");
            const std::uint64_t count = (last - first) / step + 1;  // counted: v += step may wrap
            reserveMembers(count);
            for (std::uint64_t i = 0; i < count; ++i) members.push_back(first + i * step);
            return;
        }
        for (const auto& item : items) {
            if (item.empty()) continue;
            if (std::isdigit(static_cast<unsigned char>(item[0]))) {
                reserveMembers(1);
                members.push_back(integer(item));
            } else {
                const auto other = sets.find(upper(item));
                if (other == sets.end()) fail("set " + item + " is not defined before it is used");
                if (&other->second == &members) continue;
                reserveMembers(other->second.size());
                members.insert(members.end(), other->second.begin(), other->second.end());
            }
        }
    }

    // Set lines expand (GENERATE ranges, sets named inside sets, which can double a set per
    // line): the members of all sets together are held to a multiple of what the deck
    // defines, so a few bytes of file cannot ask for gigabytes. Real decks list each node or
    // element in a handful of sets.
    void reserveMembers(std::uint64_t count)
    {
        const std::uint64_t limit =
            kMemberSlack + kMembersPerDefinedId * (mDeck.nodeIds.size() + mElementsDefined);
        if (count > limit || mSetMembers > limit - count) {
            fail("the sets list more than " + std::to_string(limit) + " ids in all, " +
                std::to_string(kMembersPerDefinedId) + " per node and element defined before them");
        }
        mSetMembers += count;
    }

    void finishElementLine()
    {
        if (mPending.empty()) return;
        InpElementBlock& block = mDeck.elements.back();
        if (mPending.size() != std::size_t(block.type->nodes) + 1) {
            fail("element " + std::to_string(mPending[0]) + " of type " + block.type->name +
                " needs " + std::to_string(block.type->nodes) + " nodes");
        }
        block.ids.push_back(mPending[0]);
        ++mElementsDefined;
        for (std::size_t i = 1; i < mPending.size(); ++i) {
            const auto at = mDeck.nodeIndex.find(mPending[i]);
            if (at == mDeck.nodeIndex.end())
                fail("element " + std::to_string(mPending[0]) + " names undefined node " +
                    std::to_string(mPending[i]));
            block.connectivity.push_back(at->second);
        }
        if (!mCurrentSet.empty()) mDeck.elementSets[mCurrentSet].push_back(mPending[0]);
        mPending.clear();
    }

    // "** vdbmesh load: case=torsion set=SUPERIOR axis=0,0,1 centre=x,y,z angle=0.01"
    void loadComment(const std::string& line)
    {
        static const char kTag[] = "** vdbmesh load:";
        if (line.rfind(kTag, 0) != 0) return;
        std::istringstream s(line.substr(sizeof kTag - 1));
        std::string item;
        InpLoad& load = mDeck.load;
        while (s >> item) {
            const auto eq = item.find('=');
            if (eq == std::string::npos) continue;
            const std::string key = item.substr(0, eq), value = item.substr(eq + 1);
            auto vector = [&](std::array<double, 3>& v) {
                const auto parts = splitCommas(value);
                if (parts.size() != 3)
                    fail("vdbmesh load comment: " + key + " needs three numbers");
                for (int a = 0; a < 3; ++a) v[a] = number(parts[a]);
            };
            if (key == "case")
                load.loadCase = value;
            else if (key == "set")
                load.reactionSet = upper(value);
            else if (key == "moment-set")
                load.momentSet = upper(value);
            else if (key == "axis")
                vector(load.axis);
            else if (key == "centre")
                vector(load.centre);
            else if (key == "angle" || key == "displacement")
                load.value = number(value);
        }
    }

    std::string mPath;
    std::size_t mLine = 0;
    KeywordLine mKeyword;
    std::string mCurrentSet;
    std::vector<std::uint64_t> mPending;  // the element being read (id, nodes...)
    std::uint64_t mElementsDefined = 0;
    std::uint64_t mSetMembers = 0;  // in all *NSET and *ELSET data lines so far
    InpDeck mDeck;
};

}  // namespace

const InpElementType*
findInpElementType(const std::string& name)
{
    for (const auto& t : kTypes) {
        if (name == t.name) return &t;
    }
    return nullptr;
}

std::size_t
InpDeck::elementCount() const
{
    std::size_t n = 0;
    for (const auto& b : elements) n += b.ids.size();
    return n;
}

InpDeck
readInpDeck(const std::string& path)
{
    return Parser(path).run();
}

}  // namespace vdbmesh
