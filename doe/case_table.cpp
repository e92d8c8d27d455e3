#include "doe/case_table.hpp"

#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstring>
#include <fstream>
#include <map>
#include <sstream>

#include "core/error.hpp"

namespace crushpad::doe {

namespace {

std::string number(double v) {
    if (std::isnan(v)) return "nan";
    char buffer[64];
    const auto result = std::to_chars(buffer, buffer + sizeof buffer, v);
    return std::string(buffer, result.ptr);
}

bool parse_double(const std::string& text, double& out) {
    if (text == "nan") {
        out = std::nan("");
        return true;
    }
    const auto result = std::from_chars(text.data(), text.data() + text.size(), out);
    return result.ec == std::errc() && result.ptr == text.data() + text.size();
}

std::string quoted(const std::string& text) {
    std::string out = "\"";
    for (char c : text) {
        if (c == '"') out += "\"\"";
        else if (c == '\n' || c == '\r') out += ' ';
        else out += c;
    }
    return out + "\"";
}

// Splits one CSV line; a quoted field may hold commas and doubled quotes. False when a quote is
// left open.
bool split_fields(const std::string& line, std::vector<std::string>& fields) {
    fields.clear();
    std::string field;
    bool in_quotes = false;
    for (std::size_t i = 0; i < line.size(); ++i) {
        const char c = line[i];
        if (in_quotes) {
            if (c == '"' && i + 1 < line.size() && line[i + 1] == '"') {
                field += '"';
                ++i;
            } else if (c == '"') {
                in_quotes = false;
            } else {
                field += c;
            }
        } else if (c == '"') {
            in_quotes = true;
        } else if (c == ',') {
            fields.push_back(field);
            field.clear();
        } else {
            field += c;
        }
    }
    fields.push_back(field);
    return !in_quotes;
}

void check_response_names(const std::vector<std::string>& responses) {
    for (const auto& r : responses)
        if (r.empty() || r.find_first_of(",\"\n()#") != std::string::npos)
            throw Error("response name '" + r +
                        "' must be non-empty without ',', '\"', '(', ')', '#' or a line break");
}

// The quality column: "valid", or "invalid: " and the reasons joined by " | " (a reason may hold
// "; " itself, so Quality::text()'s separator would not read back).
const std::string reason_separator = " | ";

std::string quality_field(const core::Quality& quality) {
    if (quality.valid) return "valid";
    std::string out = "invalid: ";
    for (std::size_t i = 0; i < quality.reasons.size(); ++i) out += (i ? reason_separator : "") + quality.reasons[i];
    return out;
}

// The quality column back into a core::Quality.
bool parse_quality(const std::string& text, core::Quality& quality) {
    quality = core::Quality{};
    if (text == "valid" || text == "-") return true;  // "-": a failed case has no run to judge
    const std::string prefix = "invalid: ";
    if (text.rfind(prefix, 0) != 0) return false;
    std::size_t start = prefix.size();
    while (true) {
        const std::size_t end = text.find(reason_separator, start);
        quality.invalidate(text.substr(start, end == std::string::npos ? std::string::npos : end - start));
        if (end == std::string::npos) return true;
        start = end + reason_separator.size();
    }
}

bool parse_record(const std::string& line, const std::vector<Factor>& factors,
                  const std::vector<std::string>& responses, CaseRecord& record) {
    std::vector<std::string> f;
    if (!split_fields(line, f) || f.size() != 5 + factors.size() + responses.size()) return false;
    double index = 0.0;
    if (!parse_double(f[0], index) || index < 0 || index != std::floor(index)) return false;
    record = CaseRecord{};
    record.input.index = static_cast<int>(index);
    if (f[1] == "ok") record.status = CaseStatus::Ok;
    else if (f[1] == "failed") record.status = CaseStatus::Failed;
    else return false;
    if (!parse_double(f[2], record.wall_time)) return false;
    std::size_t k = 3;
    for (const auto& factor : factors) {
        const std::string& text = f[k++];
        if (factor.kind == FactorKind::Categorical) {
            record.input.choices.emplace_back(factor.name, text);
        } else {
            double v = 0.0;
            if (!parse_double(text, v)) return false;
            record.input.values.emplace_back(factor.name, v);
        }
    }
    for (const auto& r : responses) {
        double v = 0.0;
        if (!parse_double(f[k++], v)) return false;
        record.responses.scalars[r] = v;
    }
    if (!parse_quality(f[k++], record.responses.quality)) return false;
    record.error = f[k];
    return true;
}

struct ParsedTable {
    std::vector<CaseRecord> records;
    bool has_header = false;
    std::size_t valid_end = 0;  // bytes of whole, valid lines
};

ParsedTable parse_table(const std::string& content, const std::filesystem::path& file,
                        const std::vector<Factor>& factors,
                        const std::vector<std::string>& responses) {
    ParsedTable table;
    const std::string header = case_table_header(factors, responses);
    std::size_t start = 0;
    int line_number = 0;
    std::map<int, std::size_t> position;  // index -> slot in records (a later row wins)
    while (start < content.size()) {
        const std::size_t end = content.find('\n', start);
        if (end == std::string::npos) break;  // a final line without newline is torn: ignore it
        const std::string line = content.substr(start, end - start);
        ++line_number;
        const bool last = end + 1 == content.size();
        if (line_number == 1) {
            if (line != header)
                throw Error(file.string() + ": its header\n  " + line +
                            "\ndoes not match this study's\n  " + header +
                            "\n(the factors or responses changed, or the table was written before cases "
                            "carried their quality): it is kept as it is; write this study to a new results "
                            "directory (--out NEW_DIR)");
            table.has_header = true;
        } else {
            CaseRecord record;
            if (!parse_record(line, factors, responses, record)) {
                if (last) break;  // torn by a crash mid-line: dropped, the case is rerun
                throw Error(file.string() + ":" + std::to_string(line_number) +
                            ": malformed row in the middle of the table; fix or delete the row");
            }
            const auto found = position.find(record.input.index);
            if (found == position.end()) {
                position[record.input.index] = table.records.size();
                table.records.push_back(std::move(record));
            } else {
                table.records[found->second] = std::move(record);
            }
        }
        start = end + 1;
        table.valid_end = start;
    }
    return table;
}

std::string read_all(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw Error("cannot read " + file.string());
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void write_fully(int fd, const std::string& text, const std::filesystem::path& file) {
    // One write(2) for the whole line; a short write (disk full) is completed and reported.
    std::size_t done = 0;
    while (done < text.size()) {
        const ssize_t w = ::write(fd, text.data() + done, text.size() - done);
        if (w < 0) {
            if (errno == EINTR) continue;
            throw Error("cannot append to " + file.string() + ": " + std::strerror(errno));
        }
        done += static_cast<std::size_t>(w);
    }
    if (::fdatasync(fd) != 0)
        throw Error("cannot flush " + file.string() + ": " + std::strerror(errno));
}

}  // namespace

std::string case_table_header(const std::vector<Factor>& factors,
                              const std::vector<std::string>& responses) {
    std::string h = "index,status,wall_time (s)";
    for (const auto& f : factors) {
        h += "," + f.name;
        if (!f.unit.empty() && f.kind != FactorKind::Categorical) h += " (" + f.unit + ")";
    }
    for (const auto& r : responses) h += "," + r;
    return h + ",quality,error";
}

std::vector<CaseRecord> read_case_table(const std::filesystem::path& file,
                                        const std::vector<Factor>& factors,
                                        const std::vector<std::string>& responses) {
    check_response_names(responses);
    if (!std::filesystem::exists(file)) return {};
    return parse_table(read_all(file), file, factors, responses).records;
}

CaseTableWriter::CaseTableWriter(std::filesystem::path file, std::vector<Factor> factors,
                                 std::vector<std::string> responses)
    : file_(std::move(file)), factors_(std::move(factors)), responses_(std::move(responses)) {
    validate_factors(factors_);
    check_response_names(responses_);
    if (file_.has_parent_path()) std::filesystem::create_directories(file_.parent_path());
    bool need_header = true;
    if (std::filesystem::exists(file_)) {
        const std::string content = read_all(file_);
        const ParsedTable table = parse_table(content, file_, factors_, responses_);
        need_header = !table.has_header;
        // Cut a torn final line so the next row starts on a line of its own.
        if (table.valid_end != content.size())
            std::filesystem::resize_file(file_, table.valid_end);
    }
    fd_ = ::open(file_.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (fd_ < 0) throw Error("cannot open " + file_.string() + " for appending: " + std::strerror(errno));
    if (need_header) write_fully(fd_, case_table_header(factors_, responses_) + "\n", file_);
}

CaseTableWriter::~CaseTableWriter() {
    if (fd_ >= 0) ::close(fd_);
}

void CaseTableWriter::append(const CaseRecord& record) {
    std::string line = std::to_string(record.input.index);
    line += record.status == CaseStatus::Ok ? ",ok," : ",failed,";
    line += number(record.wall_time);
    for (const auto& f : factors_) {
        line += ',';
        if (f.kind == FactorKind::Categorical) line += record.input.choice(f.name);
        else line += number(record.input.value(f.name));
    }
    for (const auto& r : responses_) {
        const auto found = record.responses.scalars.find(r);
        line += ',';
        line += number(found == record.responses.scalars.end() ? std::nan("") : found->second);
    }
    // A failed case has no run whose quality could be stated: "-", not "valid".
    const std::string quality = record.status == CaseStatus::Ok ? quality_field(record.responses.quality) : "-";
    line += ',' + quoted(quality) + ',' + quoted(record.error) + '\n';
    const std::lock_guard lock(mutex_);
    write_fully(fd_, line, file_);
}

}  // namespace crushpad::doe
