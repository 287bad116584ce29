// One executable for the field area: runs each test class in turn.
#include <QCoreApplication>
#include <QTest>

int runFieldFileTests(int argc, char** argv);
int runFieldValidationTests(int argc, char** argv);

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    int failures = 0;
    failures += runFieldFileTests(argc, argv);
    failures += runFieldValidationTests(argc, argv);
    return failures == 0 ? 0 : 1;
}
