// The `noc` command line: finds the subcommand, parses its options with CLI11, runs it, and
// turns every error into one message on stderr ("noc <command>: error (<kind>): ...") and a
// non-zero exit: 2 for a bad command line, 1 for anything else.
#include "noc/cli/commands.hpp"
#include "noc/cli/help.hpp"
#include "noc/cli/options.hpp"
#include "noc/runtime/atomic_file.hpp"
#include "noc/runtime/errors.hpp"
#include "noc/runtime/host_memory.hpp"
#include "noc/version.hpp"

#include <cctype>
#include <cstdio>
#include <cstring>
#include <exception>
#include <memory>
#include <new>
#include <string>

namespace noc::cli {

#ifdef NOC_WITH_STUDIO
Command studio_command(); // cmd_studio.cpp, where noc is built with cpp-httplib
#endif

const std::vector<Command>& all_commands() {
    static const std::vector<Command> commands = {devices_command(),
                                                  sdf_command(),
                                                  bake_command(),
                                                  info_command(),
                                                  infer_command(),
                                                  eval_command(),
                                                  render_command(),
                                                  scene_command(),
                                                  edit_command(),
                                                  refine_command(),
                                                  convert_command(),
                                                  merge_command(),
                                                  atlas_command()
#ifdef NOC_WITH_STUDIO
                                                      ,
                                                  studio_command()
#endif
    };
    return commands;
}

namespace {

// The command's CLI11 app: its options, one help flag, later values of an option replacing
// earlier ones (as the hand-written parser did), and unknown arguments kept for the "did you
// mean" message rather than CLI11's own.
std::unique_ptr<CLI::App> make_app(const Command& c, std::function<int()>& work) {
    auto app = std::make_unique<CLI::App>(c.summary, "noc " + c.name);
    app->set_help_flag("-h,--help", "this usage, before any work");
    app->option_defaults()->multi_option_policy(CLI::MultiOptionPolicy::TakeLast);
    app->allow_extras();
    work = c.define(*app);
    const Command* cmd = &c;
    app->formatter_fn([cmd](const CLI::App* a, std::string, CLI::AppFormatMode) {
        return command_help(*a, *cmd);
    });
    return app;
}

bool looks_like_option(const std::string& a) {
    return a.size() > 1 && a[0] == '-' && !std::isdigit(static_cast<unsigned char>(a[1])) &&
           a[1] != '.';
}

// Unknown options and surplus arguments, named (with the closest known option), first of all
// errors: a typo explains the errors that follow from it.
void check_leftovers(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::Option* o : app.get_options()) {
        for (const std::string& l : o->get_lnames())
            names.push_back("--" + l);
        for (const std::string& s : o->get_snames())
            names.push_back("-" + s);
    }
    for (const std::string& a : app.remaining()) {
        if (!looks_like_option(a)) continue;
        const std::string name = a.substr(0, a.find('='));
        const std::string near = closest_name(name, names);
        fail("unknown option " + name + (near.empty() ? "" : " (did you mean " + near + "?)"));
    }
    if (!app.remaining().empty()) fail("unexpected argument '" + app.remaining()[0] + "'");
}

std::vector<std::string> command_names() {
    std::vector<std::string> names;
    for (const Command& c : all_commands())
        names.push_back(c.name);
    return names;
}

int run_command(const Command& c, int argc, char** argv) {
    std::function<int()> work;
    std::unique_ptr<CLI::App> app = make_app(c, work);
    // --help (or -h) anywhere after the command answers before anything is parsed or read, so
    // a command line with a mistake still shows its usage.
    for (int i = 2; i < argc; ++i)
        if (!std::strcmp(argv[i], "--help") || !std::strcmp(argv[i], "-h")) {
            std::fputs(app->help().c_str(), stdout);
            return 0;
        }
    try {
        app->parse(argc - 1, argv + 1);
    } catch (const CLI::CallForHelp&) {
        std::fputs(app->help().c_str(), stdout);
        return 0;
    } catch (const CLI::ParseError& e) {
        check_leftovers(*app);
        fail(e.what());
    }
    check_leftovers(*app);
    return work();
}

} // namespace

int run(int argc, char** argv) {
    if (argc < 2 || !std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h") ||
        !std::strcmp(argv[1], "help")) {
        std::fputs(main_help(all_commands()).c_str(), argc < 2 ? stderr : stdout);
        return argc < 2 ? 2 : 0;
    }
    if (!std::strcmp(argv[1], "--version")) {
        std::printf("noc %s\n", kVersion);
        return 0;
    }
    const std::string cmd = argv[1];
    const Command* command = nullptr;
    for (const Command& c : all_commands())
        if (c.name == cmd) command = &c;
    if (!command) {
        const std::string near = closest_name(cmd, command_names());
        std::fprintf(stderr,
                     "noc: error (invalid argument): unknown %s '%s'%s%s%s; noc --help lists the "
                     "commands\n",
                     looks_like_option(cmd) ? "option" : "command", cmd.c_str(),
                     near.empty() ? "" : " (did you mean '", near.c_str(),
                     near.empty() ? "" : "'?)");
        return 2;
    }
    install_temporary_cleanup(); // an interrupted command leaves no temporary behind
    map_large_host_blocks();     // a bake's freed groups leave no resident heap behind
    try {
        return run_command(*command, argc, argv);
    } catch (const noc::Error& e) {
        std::fprintf(stderr, "noc %s: error (%s): %s\n", cmd.c_str(),
                     noc::error_kind_name(e.kind()), e.what());
        return e.kind() == noc::ErrorKind::InvalidArgument ? 2 : 1;
    } catch (const std::bad_alloc&) {
        // What was being done, when a step said so (runtime/host_memory.hpp, Activity).
        const std::string doing = current_activity();
        std::fprintf(stderr, "noc %s: error: out of memory%s%s\n", cmd.c_str(),
                     doing.empty() ? "" : " while ", doing.c_str());
        return 1;
    } catch (const std::exception& e) {
        std::fprintf(stderr, "noc %s: error: %s\n", cmd.c_str(), e.what());
        return 1;
    }
}

} // namespace noc::cli
