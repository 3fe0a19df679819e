#include "cli/parse_errors.h"

#include "path/suggest.h"

namespace flypath::cli {

namespace {

std::vector<std::string> commandNames(const CLI::App& app) {
    std::vector<std::string> names;
    for (const CLI::App* sub : app.get_subcommands({}))
        names.push_back(sub->get_name());
    return names;
}

/// The command given on the command line, if any (CLI11 knows it once it parsed it).
const CLI::App* givenCommand(const CLI::App& app) {
    for (const CLI::App* sub : app.get_subcommands({})) {
        if (sub->parsed())
            return sub;
    }
    return nullptr;
}

std::string didYouMean(const std::string& word, const std::vector<std::string>& candidates) {
    const std::string match = closestMatch(word, candidates);
    return match.empty() ? std::string() : "; did you mean '" + match + "'?";
}

}  // namespace

std::vector<std::string> optionNames(const CLI::App& command) {
    std::vector<std::string> names;
    for (const CLI::Option* option : command.get_options()) {
        for (const std::string& name : option->get_lnames())
            names.push_back("--" + name);
        for (const std::string& name : option->get_snames())
            names.push_back("-" + name);
    }
    return names;
}

std::string describeParseError(const CLI::App& app, const CLI::ParseError& e,
                               const std::vector<std::string>& args) {
    const CLI::App* command = givenCommand(app);
    const std::string name = command ? command->get_name() : std::string();
    if (!command && !args.empty() && args.front().rfind('-', 0) != 0) {
        return "unknown command '" + args.front() + "'" +
               didYouMean(args.front(), commandNames(app)) +
               " Commands: " + joinNames(commandNames(app));
    }
    if (!command && dynamic_cast<const CLI::RequiredError*>(&e)) {
        return "a command is required: " + joinNames(commandNames(app)) +
               " (flypath --help says what each does)";
    }
    if (command && dynamic_cast<const CLI::ExtrasError*>(&e)) {
        // The first unexpected argument: an option that does not exist, or
        // one argument too many.
        for (const std::string& arg : command->remaining()) {
            if (arg.size() > 1 && arg[0] == '-') {
                const std::string option = arg.substr(0, arg.find('='));
                return "unknown option '" + option + "' for flypath " + name +
                       didYouMean(option, optionNames(*command)) + " (flypath " + name +
                       " --help lists its options)";
            }
        }
        const std::vector<std::string> extra = command->remaining();
        if (!extra.empty()) {
            return "unexpected argument '" + extra.front() + "' for flypath " + name +
                   " (flypath " + name + " --help shows its usage)";
        }
    }
    return e.what();
}

}  // namespace flypath::cli
