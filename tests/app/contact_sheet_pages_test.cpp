// A contact sheet of many rows (issue 14 item 10): past Cairo's 32767 px the old sheet wrote
// through a NULL surface (SIGSEGV); now Cairo's failure is a SystemError with its message, and
// ContactPages splits the rows so that every page can be drawn.
#include <gtest/gtest.h>

#include <string>

#include "app/contact_sheet.h"
#include "core/error.h"

namespace unfurl {
namespace {

Image Grey(int w, int h, std::uint8_t v) {
  Image image(w, h);
  for (std::size_t k = 0; k < image.rgba.size(); ++k) image.rgba[k] = (k % 4 == 3) ? 255 : v;
  return image;
}

// `count` rows of one view each, `cells` thumbnails of 16:9 frames a row (row k's grey is k)
std::vector<ContactRow> Rows(int count, int cells) {
  std::vector<ContactRow> rows;
  for (int k = 0; k < count; ++k) {
    ContactRow row;
    row.title = "v" + std::to_string(k);
    for (int c = 0; c < cells; ++c) row.cells.push_back({Grey(32, 18, static_cast<std::uint8_t>(k)), "frame 0"});
    rows.push_back(std::move(row));
  }
  return rows;
}

// 220 rows of 200 x 113 px thumbnails: 165 px a row, 36 000 px in all
TEST(ContactSheetPagesTest, TooTallForCairoIsAnErrorNotACrash) {
  const std::vector<ContactRow> rows = Rows(220, 2);
  try {
    MakeContactSheet(rows);
    FAIL() << "no error for a sheet taller than Cairo draws";
  } catch (const SystemError& e) {
    EXPECT_EQ(std::string(e.what()), "contact sheet: error: cairo cannot make a 442 x 36322"
                                     " px picture: invalid value (typically too big) for the size of the input "
                                         "(surface, pattern, etc.)");
  }
}

TEST(ContactSheetPagesTest, ManyRowsSplitIntoPagesEachDrawn) {
  EXPECT_EQ(ContactSheetHeight(Rows(220, 2)), 16 + 220 * 165 + 16 - 10);
  const std::vector<std::vector<ContactRow>> pages = ContactPages(Rows(220, 2));
  ASSERT_EQ(pages.size(), 3u);  // 16384 px a page: 99 rows of 165 px
  std::size_t next = 0;
  for (const std::vector<ContactRow>& page : pages) {
    EXPECT_LE(ContactSheetHeight(page), kContactSheetMaxHeightPx);
    for (const ContactRow& row : page) EXPECT_EQ(row.title, "v" + std::to_string(next++));  // in order, each once
    const Image sheet = MakeContactSheet(page);
    EXPECT_EQ(sheet.height, ContactSheetHeight(page));
  }
  EXPECT_EQ(next, 220u);
  EXPECT_EQ(pages[0].size(), 99u);
  // a render of a few views keeps its one sheet
  EXPECT_EQ(ContactPages(Rows(5, 8)).size(), 1u);
  EXPECT_EQ(ContactPages({}).size(), 1u);
}

TEST(ContactSheetPagesTest, PageNames) {
  EXPECT_EQ(ContactSheetName(0), "contact_sheet.png");
  EXPECT_EQ(ContactSheetName(1), "contact_sheet_2.png");
  EXPECT_EQ(ContactSheetName(11), "contact_sheet_12.png");
}

// a frame far taller than wide (--size 16x4096) no longer makes a row taller than a page
TEST(ContactSheetPagesTest, TallFrameThumbnailIsCappedInHeight) {
  const Image thumb = ContactThumbnail(Grey(16, 4096, 90));
  EXPECT_EQ(thumb.height, kContactThumbMaxHeightPx);
  EXPECT_EQ(thumb.width, 2);
  const Image wide = ContactThumbnail(Grey(320, 180, 90));
  EXPECT_EQ(wide.width, kContactThumbWidthPx);
  EXPECT_EQ(wide.height, 113);
  // a cell holding its thumbnail draws the same sheet as one holding the whole frame
  std::vector<ContactRow> whole(1), thumbs(1);
  whole[0].cells.push_back({Grey(320, 180, 90), "frame 0"});
  thumbs[0].cells.push_back({wide, "frame 0"});
  EXPECT_EQ(MakeContactSheet(whole).rgba, MakeContactSheet(thumbs).rgba);
}

}  // namespace
}  // namespace unfurl
