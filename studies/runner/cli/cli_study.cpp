// crushpad run (a study file) and crushpad schema (the keys every study kind accepts).
#include <cstdio>
#include <fstream>
#include <sstream>

#include "studies/runner/results/atomic_file.hpp"
#include "studies/runner/cli/cli_commands.hpp"
#include "studies/runner/schema/schema_docs.hpp"
#include "studies/runner/schema/study_file.hpp"

namespace crushpad::studies::cli {
namespace {

struct RunOptions {
    std::string study;
    std::string out;
};

// The options of crushpad run.
void declare(CLI::App& c, RunOptions& o) {
    c.add_option("study", o.study, "the study file, e.g. studies/crush_chart.toml")->required();
    c.add_option("--out", o.out, "result directory (default: results/<study name>)");
}

int run_study(const RunOptions& o, const Context& ctx) {
    const StudyFile study = load_study(o.study);
    const std::filesystem::path dir = o.out.empty() ? std::filesystem::path("results") / study.name : std::filesystem::path(o.out);
    ResultDir results(dir);
    const Progress progress = [&](double fraction, std::string_view what) {
        if (!ctx.err_is_terminal) return;
        char buf[16];
        std::snprintf(buf, sizeof buf, "[%3.0f%%] ", 100.0 * fraction);
        ctx.err << "\r\033[K" << buf << study.name << ": " << what << std::flush;
        if (fraction >= 1.0) ctx.err << "\n";
    };
    const StudyOutcome outcome = study.kind->run(study, results, progress);
    ctx.out << "study '" << study.name << "' (" << study.kind->name << "): wrote " << dir.string() << "/\n";
    for (const std::string& f : results.files()) ctx.out << "  " << f << "\n";
    for (const std::string& line : outcome.lines) ctx.out << line << "\n";
    if (outcome.verdict) ctx.out << "verdict: " << outcome.verdict_text << " (summary.json has every check)\n";
    return 0;
}

struct SchemaOptions {
    std::string kind;
    bool markdown = false;
    std::string update;
};

// The options of crushpad schema.
void declare(CLI::App& c, SchemaOptions& o) {
    c.add_option("kind", o.kind, "only this study kind");
    c.add_flag("--markdown", o.markdown, "print the Markdown key tables of studies/README.md");
    c.add_option("--update", o.update, "rewrite the generated key reference inside this README");
}

std::string plain_text(const Schema& schema, const std::string& prefix = "") {
    std::string out;
    for (const KeySpec& k : schema.keys()) {
        out += "  " + prefix + k.path + "  (" + type_name(k.type);
        if (k.type == ValueType::Quantity || k.type == ValueType::Quantities)
            out += ", " + std::string(core::dimension_name(k.dimension)) + " in " + std::string(core::si_unit(k.dimension));
        out += ") ";
        out += k.default_literal ? "default " + *k.default_literal : k.optional ? "optional" : "required";
        if (const std::string v = k.valid_text(); !v.empty()) out += "; valid: " + v;
        out += "\n      " + k.doc + "\n";
        if (k.item_schema) out += plain_text(*k.item_schema, prefix + k.path + "[].");
    }
    return out;
}

int run_schema(const SchemaOptions& o, const Context& ctx) {
    if (!o.update.empty()) {
        std::ifstream in(o.update, std::ios::binary);
        if (!in) throw Error("cannot read '" + o.update + "'");
        std::ostringstream text;
        text << in.rdbuf();
        write_text_atomically(o.update, replace_generated_section(text.str(), schema_markdown()));
        ctx.out << "updated the key reference in " << o.update << "\n";
        return 0;
    }
    if (o.markdown && o.kind.empty()) {
        ctx.out << schema_markdown();
        return 0;
    }
    std::vector<const StudyKind*> kinds;
    if (!o.kind.empty()) {
        const StudyKind* k = find_kind(o.kind);
        if (!k) {
            std::string names;
            for (const StudyKind& s : study_kinds()) names += (names.empty() ? "" : ", ") + s.name;
            throw Error("unknown study kind '" + o.kind + "'; known kinds: " + names);
        }
        kinds.push_back(k);
    } else {
        for (const StudyKind& k : study_kinds()) kinds.push_back(&k);
    }
    if (o.markdown) {
        for (const StudyKind* k : kinds) ctx.out << schema_table_markdown(k->schema);
        return 0;
    }
    ctx.out << "every study:\n" << plain_text(common_schema());
    for (const StudyKind* k : kinds) ctx.out << "\nkind " << k->name << ": " << k->summary << "\n" << plain_text(k->schema);
    return 0;
}

}  // namespace

Command add_run(CLI::App& app, const Context& ctx) {
    return subcommand(app, ctx, "run", "run a study file (TOML); results go to results/<study name>/", declare, run_study);
}

Command add_schema(CLI::App& app, const Context& ctx) {
    return subcommand(app, ctx, "schema",
                      "the keys of study files: type, unit, default, valid range, meaning", declare, run_schema);
}

}  // namespace crushpad::studies::cli
