# One unlabelled detection (DESIGN.md §9): the values the scan's sensor kind returns.
float64 range                      # m (RANGE, RANGE_BEARING)
float64 bearing                    # rad, relative to the heading, in (-pi, pi] (BEARING, RANGE_BEARING)
