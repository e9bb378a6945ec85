// host/preview/keys.cpp: what each key does, and the list that F1 and the README show.
#include "preview/keys.h"

#include "support.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <sstream>

namespace rt {
namespace {

TEST(Keys, LettersInEitherCaseAndThePlusAndMinusCharacters) {
    EXPECT_EQ(actionForCharacter(U'm'), Action::cycleMethod);
    EXPECT_EQ(actionForCharacter(U'M'), Action::cycleMethod);
    EXPECT_EQ(actionForCharacter(U'b'), Action::switchBackend);
    EXPECT_EQ(actionForCharacter(U'R'), Action::retryGpu);
    EXPECT_EQ(actionForCharacter(U'+'), Action::moreSamples);
    EXPECT_EQ(actionForCharacter(U'-'), Action::fewerSamples);
    EXPECT_EQ(actionForCharacter(U'S'), Action::save);
    EXPECT_EQ(actionForCharacter(U'q'), Action::quit);
    EXPECT_EQ(actionForCharacter(U'x'), std::nullopt);
    EXPECT_EQ(actionForCharacter(U'\u00e9'), std::nullopt);
}

TEST(Keys, TheListNamesEveryActionOnce) {
    for (const Action action : {Action::cycleMethod, Action::switchBackend, Action::retryGpu, Action::moreSamples,
                                Action::fewerSamples, Action::save, Action::help, Action::quit})
        EXPECT_EQ(std::ranges::count(keyBindings(), action, &KeyBinding::action), 1);
}

TEST(Keys, TheReadmeShowsTheListAsTheProgramPrintsIt) {
    const std::string readme = test::readText(test::sourceDirectory() / "README.md");
    std::istringstream lines(keyList());
    for (std::string line; std::getline(lines, line);)
        EXPECT_NE(readme.find(line + "\n"), std::string::npos) << "README.md lacks: " << line;
}

}  // namespace
}  // namespace rt
