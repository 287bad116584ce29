// One executable for the planning area: runs each test class in turn.
#include <QCoreApplication>

int runPlannerTests(int argc, char** argv);
int runPlannerFieldTests(int argc, char** argv);

int main(int argc, char** argv)
{
    QCoreApplication app(argc, argv);
    int failures = 0;
    failures += runPlannerTests(argc, argv);
    failures += runPlannerFieldTests(argc, argv);
    return failures == 0 ? 0 : 1;
}
