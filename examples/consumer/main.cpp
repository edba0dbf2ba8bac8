#include <mrtt/mrtt.hpp>

#include <iostream>

int main() {
  const mrtt::Instance step = mrtt::random_instance({.robots = 6, .targets = 3, .team_size = 2});
  const mrtt::Assignment plan = mrtt::solve(step).assignment;
  std::cout << "consumer: " << plan.teams.size() << " teams, value " << plan.value << '\n';
  return plan.teams.size() == 3 ? 0 : 1;
}
