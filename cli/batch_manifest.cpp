#include "batch_manifest.h"

#include "vdbmesh/util/errors.h"
#include "vdbmesh/util/whole_file.h"

#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <map>
#include <sstream>

namespace vdbmesh::cli {

namespace fs = std::filesystem;

namespace {

const std::vector<std::string> kBatchOwnedOptions = {
    "-o", "--output", "--threads", "--report", "-q", "--quiet", "-h", "--help"};

std::string
trim(const std::string& s)
{
    const auto b = s.find_first_not_of(" \t\r");
    if (b == std::string::npos) return "";
    return s.substr(b, s.find_last_not_of(" \t\r") - b + 1);
}

// One CSV record (RFC 4180 quoting, on one line).
std::vector<std::string>
splitCsvLine(const std::string& line, bool& openQuote)
{
    std::vector<std::string> fields(1);
    bool quoted = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (quoted) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                fields.back() += '"';
                ++i;
            } else if (c == '"') {
                quoted = false;
            } else {
                fields.back() += c;
            }
        } else if (c == '"') {
            quoted = true;
        } else if (c == ',') {
            fields.emplace_back();
        } else {
            fields.back() += c;
        }
    }
    openQuote = quoted;
    for (auto& f : fields) f = trim(f);
    return fields;
}

std::string
resolve(const fs::path& folder, const std::string& path)
{
    const fs::path p(path);
    return p.is_absolute() || folder.empty() ? p.string()
                                             : (folder / p).lexically_normal().string();
}

void
checkJob(const std::string& where, const BatchJob& job)
{
    if (job.input.empty()) throw InputError(where + ": no input");
    if (job.output.empty()) throw InputError(where + ": no output");
    for (const auto& o : job.options) {
        const std::string name = o.substr(0, o.find('='));
        if (std::find(kBatchOwnedOptions.begin(), kBatchOwnedOptions.end(), name) !=
            kBatchOwnedOptions.end()) {
            throw InputError(where + ": option " + name +
                " is set by the batch itself (output column, --threads, the summary)");
        }
    }
}

std::vector<BatchJob>
readCsv(const std::string& path, const std::string& text, const fs::path& folder)
{
    std::istringstream lines(text);
    std::string line;
    std::map<std::string, std::size_t> column;
    std::vector<BatchJob> jobs;
    for (std::size_t lineNo = 1; std::getline(lines, line); ++lineNo) {
        if (trim(line).empty() || trim(line)[0] == '#') continue;
        const std::string where = path + ": line " + std::to_string(lineNo);
        bool open = false;
        const auto fields = splitCsvLine(line, open);
        if (open) throw InputError(where + ": unterminated quote");
        if (column.empty()) {
            for (std::size_t i = 0; i < fields.size(); ++i) {
                std::string name = fields[i];
                std::transform(name.begin(), name.end(), name.begin(),
                    [](unsigned char c) { return char(std::tolower(c)); });
                if (name != "input" && name != "output" && name != "options") {
                    throw InputError(where + ": unknown column '" + fields[i] +
                        "' (expected input, output, options)");
                }
                column[name] = i;
            }
            if (!column.count("input") || !column.count("output")) {
                throw InputError(where + ": the header row needs the columns input and output");
            }
            continue;
        }
        if (fields.size() > column.size())
            throw InputError(
                where + ": more fields than the header's " + std::to_string(column.size()));
        auto field = [&](const char* name) {
            const auto c = column.find(name);
            return c == column.end() || c->second >= fields.size() ? std::string()
                                                                   : fields[c->second];
        };
        BatchJob job;
        job.number = jobs.size() + 1;
        job.input = field("input");
        job.output = field("output");
        try {
            job.options = splitWords(field("options"));
        } catch (const std::invalid_argument& e) {
            throw InputError(where + ": options: " + e.what());
        }
        checkJob(where, job);
        job.input = resolve(folder, job.input);
        job.output = resolve(folder, job.output);
        jobs.push_back(job);
    }
    if (column.empty())
        throw InputError(path + ": empty manifest (expected a header row: input,output,options)");
    return jobs;
}

std::vector<BatchJob>
readJson(const std::string& path, const std::string& text, const fs::path& folder)
{
    nlohmann::json doc;
    try {
        doc = nlohmann::json::parse(text);
    } catch (const nlohmann::json::exception& e) {
        throw InputError(path + ": not valid JSON (" + std::string(e.what()) + ")");
    }
    const nlohmann::json& list = doc.is_object() && doc.contains("jobs") ? doc["jobs"] : doc;
    if (!list.is_array())
        throw InputError(path + ": expected an array of jobs, or {\"jobs\": [...]}");
    std::vector<BatchJob> jobs;
    for (const auto& item : list) {
        BatchJob job;
        job.number = jobs.size() + 1;
        const std::string where = path + ": job " + std::to_string(job.number);
        if (!item.is_object())
            throw InputError(where + ": expected an object with input, output, options");
        for (const auto& [key, value] : item.items()) {
            if (key == "input" && value.is_string()) {
                job.input = value.get<std::string>();
            } else if (key == "output" && value.is_string()) {
                job.output = value.get<std::string>();
            } else if (key == "options" && value.is_string()) {
                try {
                    job.options = splitWords(value.get<std::string>());
                } catch (const std::invalid_argument& e) {
                    throw InputError(where + ": options: " + e.what());
                }
            } else if (key == "options" && value.is_array()) {
                for (const auto& o : value) {
                    if (o.is_string())
                        job.options.push_back(o.get<std::string>());
                    else if (o.is_number())
                        job.options.push_back(o.dump());
                    else
                        throw InputError(where + ": options must be strings");
                }
            } else {
                throw InputError(where + ": unexpected '" + key +
                    "' (expected input, output: strings; options: a string or an array)");
            }
        }
        checkJob(where, job);
        job.input = resolve(folder, job.input);
        job.output = resolve(folder, job.output);
        jobs.push_back(job);
    }
    return jobs;
}

}  // namespace

std::vector<std::string>
splitWords(const std::string& text)
{
    std::vector<std::string> words;
    std::string word;
    bool inWord = false;
    char quote = 0;
    for (std::size_t i = 0; i < text.size(); ++i) {
        const char c = text[i];
        if (quote) {
            if (c == quote)
                quote = 0;
            else if (c == '\\' && quote == '"' && i + 1 < text.size())
                word += text[++i];
            else
                word += c;
        } else if (c == '\'' || c == '"') {
            quote = c;
            inWord = true;
        } else if (c == '\\' && i + 1 < text.size()) {
            word += text[++i];
            inWord = true;
        } else if (c == ' ' || c == '\t') {
            if (inWord) words.push_back(word);
            word.clear();
            inWord = false;
        } else {
            word += c;
            inWord = true;
        }
    }
    if (quote) throw std::invalid_argument(std::string("unterminated ") + quote);
    if (inWord) words.push_back(word);
    return words;
}

std::vector<BatchJob>
readManifest(const std::string& path)
{
    const std::string text = readWholeFile(path, "the manifest");
    const fs::path folder = fs::path(path).parent_path();
    // JSON starts with [ or {; a CSV header cannot.
    const auto start = text.find_first_not_of(" \t\r\n");
    const bool json = start != std::string::npos && (text[start] == '[' || text[start] == '{');
    std::vector<BatchJob> jobs = json ? readJson(path, text, folder) : readCsv(path, text, folder);
    std::map<std::string, std::size_t> byOutput;
    for (const auto& job : jobs) {
        const auto [it, fresh] =
            byOutput.emplace(fs::absolute(job.output).lexically_normal().string(), job.number);
        if (!fresh) {
            throw InputError(path + ": jobs " + std::to_string(it->second) + " and " +
                std::to_string(job.number) + " both write " + job.output);
        }
    }
    return jobs;
}

}  // namespace vdbmesh::cli
