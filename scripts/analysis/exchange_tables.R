# The report's descriptive tables beside the role-exchange figures, counted
# from trials.csv's per-trial columns (docs/measures.md): where the human
# took and handed over control (the counts behind thesis Figure 3.22,
# L659, L699), the human's share of control trial by trial (Figure 3.23,
# L706), the force felt at the stylus against the device's 0-4 N
# (L222, L801), and how near the ball came to the pits (beyond the thesis:
# its faults ordered by nearness, docs/measures.md). No statistical tests:
# counts, means and extremes of the evaluation trials.

kPlaces <- c(outside = "outside", at_entrance = "at an entrance", at_exit = "at an exit",
             in_pit = "in a pit")
kInitiatives <- c(took = "took control", handed = "handed over control")
# the thesis's forces "vary between 0-4 N" (L222)
kDeviceRange_N <- 4

# a near miss: the ball's centre within this many u of a pit's edge (a
# choice: two thirds of the modified game's 1.5 u ball radius)
kNearMiss_u <- 1

place_columns <- function(initiative) paste0("human_", initiative, "_", names(kPlaces))

exchange_place_table <- function(study) {
  cols <- unlist(lapply(names(kInitiatives), place_columns))
  if (!all(cols %in% names(study$values))) return(NULL)
  d <- trial_values(study, cols)
  d <- d[d$condition %in% exchange_conditions(d), ]
  if (nrow(d) == 0) return(NULL)
  rows <- list()
  for (cond in order_conditions(unique(d$condition))) {
    for (k in names(kInitiatives)) {
      n <- vapply(place_columns(k), function(c) sum(d[[c]][d$condition == cond], na.rm = TRUE), 0)
      rows[[length(rows) + 1]] <- data.frame(condition = cond, initiative = kInitiatives[[k]],
                                             t(stats::setNames(n, names(kPlaces))), all = sum(n))
    }
  }
  do.call(rbind, rows)
}

share_by_trial_table <- function(study) {
  if (!("human_control_share" %in% names(study$values)) || is.null(study$trial)) return(NULL)
  d <- trial_values(study, "human_control_share")
  d <- d[d$condition %in% exchange_conditions(d), ]
  if (nrow(d) == 0) return(NULL)
  m <- aggregate(human_control_share ~ condition + trial, data = d, FUN = mean)
  trials <- sort(unique(m$trial))
  do.call(rbind, lapply(order_conditions(unique(m$condition)), function(cond) {
    x <- m[m$condition == cond, ]
    share <- x$human_control_share[match(trials, x$trial)]
    data.frame(condition = cond, t(stats::setNames(share, paste0("trial_", trials))))
  }))
}

felt_force_table <- function(study) {
  cols <- c("felt_force_max_N", "felt_force_p95_N")
  if (!all(cols %in% names(study$values))) return(NULL)
  d <- trial_values(study, cols)
  if (nrow(d) == 0) return(NULL)
  do.call(rbind, lapply(order_conditions(unique(d$condition)), function(cond) {
    # only trials with a measured force count (none is missing in a
    # complete study)
    x <- d[d$condition == cond & !is.na(d$felt_force_max_N), ]
    above <- sum(x$felt_force_max_N > kDeviceRange_N)
    data.frame(condition = cond, trials = nrow(x), above_4_N = above,
               above_4_N_percent = if (nrow(x) > 0) 100 * above / nrow(x) else NA,
               largest_max_N = if (nrow(x) > 0) max(x$felt_force_max_N) else NA,
               mean_max_N = mean(x$felt_force_max_N, na.rm = TRUE),
               mean_p95_N = mean(x$felt_force_p95_N, na.rm = TRUE))
  }))
}

pit_clearance_table <- function(study) {
  col <- "pit_clearance_min_u"
  if (!(col %in% names(study$values))) return(NULL)
  d <- trial_values(study, c(col, intersect("faults", names(study$values))))
  if (nrow(d) == 0) return(NULL)
  do.call(rbind, lapply(order_conditions(unique(d$condition)), function(cond) {
    # a trial without a clearance (a level without pits) does not count
    x <- d[d$condition == cond & !is.na(d[[col]]), ]
    near <- sum(x[[col]] < kNearMiss_u)
    data.frame(condition = cond, trials = nrow(x),
               faults = if ("faults" %in% names(x)) sum(x$faults) else NA,
               within_1_u = near, within_1_u_percent = if (nrow(x) > 0) 100 * near / nrow(x) else NA,
               least_u = if (nrow(x) > 0) min(x[[col]]) else NA, mean_u = mean(x[[col]]))
  }))
}

# the tables as the report shows them: counts as integers, the rest to 3
# decimals; NULL entries where trials.csv lacks the columns
exchange_tables <- function(study) {
  list(places = exchange_place_table(study), share = share_by_trial_table(study),
       force = felt_force_table(study), clearance = pit_clearance_table(study))
}

shown <- function(t, integer_cols) {
  out <- t
  for (c in names(t)) {
    if (!is.numeric(t[[c]])) next
    out[[c]] <- if (c %in% integer_cols) sprintf("%d", as.integer(round(t[[c]]))) else fmt3(t[[c]])
  }
  out
}

exchange_table_blocks <- function(tables) {
  blocks <- list()
  if (!is.null(tables$places)) {
    blocks <- c(blocks, list(block_table(
      shown(tables$places, c(names(kPlaces), "all")),
      "Where the human took and handed over control, evaluation trials, all subjects (counts; thesis Figure 3.22, L659, L699)",
      "At an entrance or exit: the ball's centre within one ball diameter of the via point (docs/measures.md).")))
  }
  if (!is.null(tables$share)) {
    blocks <- c(blocks, list(block_table(
      shown(tables$share, character(0)),
      "The human's share of control by trial, mean over subjects (thesis Figure 3.23, L706)")))
  }
  blocks
}

felt_force_blocks <- function(tables) {
  if (is.null(tables$force)) return(list())
  list(block_heading("Force felt at the stylus", 2),
       block_table(shown(tables$force, c("trials", "above_4_N")),
                   "The largest force of each evaluation trial against the device's 0-4 N (thesis L222, L801)",
                   "above_4_N: trials whose largest force felt passed 4 N; mean_p95_N: the mean of the trials' 95th percentiles."))
}

pit_clearance_blocks <- function(tables) {
  if (is.null(tables$clearance)) return(list())
  list(block_heading("Nearness to the pits", 2),
       block_table(shown(tables$clearance, c("trials", "faults", "within_1_u")),
                   "The least distance of the ball's centre to a pit's edge in each evaluation trial (beyond the thesis; its faults, Figure 3.20)",
                   "within_1_u: trials whose ball came within 1 u of a pit's edge (a trial with a fall counts); least_u, mean_u: the least and the mean of the trials' clearances."))
}

write_exchange_csv <- function(tables, dir) {
  files <- c(places = "exchange_places.csv", share = "control_share_by_trial.csv",
             force = "felt_force.csv", clearance = "pit_clearance.csv")
  for (k in names(files)) {
    t <- tables[[k]]
    if (is.null(t)) next
    for (c in names(t)) if (is.numeric(t[[c]])) t[[c]] <- fmt_full(t[[c]])
    write_table_csv(t, file.path(dir, files[[k]]))
  }
}
